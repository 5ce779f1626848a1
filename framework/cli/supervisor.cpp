#include "framework/cli/supervisor.h"

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <memory>

#include "framework/cli/spawn.h"

namespace cohort {
namespace {

using Clock = std::chrono::steady_clock;

/// One child's stdout or stderr: read as it comes, written line by line with the prefix.
struct Stream {
  int fd = -1;
  std::string prefix;  // "[name] "
  std::FILE* to = nullptr;
  std::string partial;  // the part of a line read so far

  void emit(const char* line, std::size_t n) const {
    std::fwrite(prefix.data(), 1, prefix.size(), to);
    std::fwrite(line, 1, n, to);
    std::fputc('\n', to);
    std::fflush(to);
  }
  /// Reads what is there; false at the end of the stream (then closed, the last part written).
  bool drain() {
    char buf[4096];
    for (;;) {
      const ssize_t n = read(fd, buf, sizeof buf);
      if (n > 0) {
        partial.append(buf, static_cast<std::size_t>(n));
        std::size_t start = 0;
        for (std::size_t nl; (nl = partial.find('\n', start)) != std::string::npos; start = nl + 1)
          emit(partial.data() + start, nl - start);
        partial.erase(0, start);
        continue;
      }
      if (n < 0 && (errno == EAGAIN || errno == EINTR)) return true;
      if (!partial.empty()) emit(partial.data(), partial.size());
      close(fd);
      fd = -1;
      return false;
    }
  }
};

struct Child {
  const ChildSpec* spec = nullptr;
  pid_t pid = -1;
  bool alive = false;
  int restarts_left = 0;
  bool killed = false;  // sent SIGKILL
  ChildEnd last;        // how it ended last
};

const char* signal_name(int sig) {
  switch (sig) {
    case SIGKILL: return "SIGKILL";
    case SIGTERM: return "SIGTERM";
    case SIGINT: return "SIGINT";
    case SIGSEGV: return "SIGSEGV";
    case SIGABRT: return "SIGABRT";
    case SIGBUS: return "SIGBUS";
    case SIGFPE: return "SIGFPE";
    case SIGILL: return "SIGILL";
    case SIGHUP: return "SIGHUP";
    case SIGPIPE: return "SIGPIPE";
  }
  return "a signal";
}

/// The supervisor's state: the children, their streams and where stopping stands.
class Supervisor {
 public:
  Supervisor(const SuperviseOptions& o, std::FILE* out, std::FILE* err) : o_(o), out_(out), err_(err) {}
  /// On every path out, nothing is left running (run() returns only when all have ended).
  ~Supervisor() {
    for (auto& c : children_)
      if (c->alive) {
        signal_group(*c, SIGKILL);
        waitpid(c->pid, nullptr, 0);
      }
    for (Stream& s : streams_)
      if (s.fd >= 0) close(s.fd);
  }

  void start(const ChildSpec& spec) {
    children_.push_back(std::make_unique<Child>());
    children_.back()->spec = &spec;
    children_.back()->restarts_left = spec.restarts;
    launch(*children_.back());
  }

  SuperviseResult run() {
    while (any_alive() || any_stream()) {
      wait_for_output();
      reap();
      if (o_.stop && o_.stop->load() && !terminating_) {
        result_.stopped = true;
        std::fprintf(err_, "launch: stopping every process\n");
        terminate_all();
      }
      const auto now = Clock::now();
      if (settling_ && !terminating_ && now >= settle_until_) terminate_all();
      if (!terminating_ && any_alive() && !team_alive()) terminate_all();  // companions only
      if (terminating_ && now >= kill_at_) kill_all();
      if (!any_alive() && any_stream() && now >= drain_until_) break;  // a grandchild holds a pipe
    }
    for (const auto& c : children_) result_.ends.push_back(c->last);
    return result_;
  }

 private:
  void launch(Child& c) {
    const Spawned s = spawn(c.spec->argv);
    c.pid = s.pid;
    c.alive = true;
    c.killed = false;
    const std::string prefix = "[" + c.spec->name + "] ";
    streams_.push_back({s.out, prefix, out_, {}});
    streams_.push_back({s.err, prefix, err_, {}});
  }

  void wait_for_output() {
    std::vector<pollfd> fds;
    std::vector<Stream*> which;
    for (Stream& s : streams_)
      if (s.fd >= 0) {
        fds.push_back({s.fd, POLLIN, 0});
        which.push_back(&s);
      }
    if (fds.empty()) {
      usleep(20000);
      return;
    }
    if (poll(fds.data(), fds.size(), 20) <= 0) return;  // timeout, or a signal
    for (std::size_t i = 0; i < fds.size(); ++i)
      if (fds[i].revents) which[i]->drain();
  }

  void reap() {
    for (auto& c : children_) {
      if (!c->alive) continue;
      int st = 0;
      if (waitpid(c->pid, &st, WNOHANG) != c->pid) continue;
      c->alive = false;
      ChildEnd end{c->spec->name, 0, 0};
      if (WIFEXITED(st)) end.status = WEXITSTATUS(st);
      if (WIFSIGNALED(st)) {
        end.signal = WTERMSIG(st);
        end.status = 128 + end.signal;
      }
      c->last = end;
      if (!any_alive()) drain_until_ = Clock::now() + std::chrono::seconds(1);
      if (end.failed()) failed(*c, end);
    }
  }

  void failed(Child& c, const ChildEnd& end) {
    const bool stopping = terminating_ || settling_;
    if (!stopping && c.restarts_left != 0) {
      if (c.restarts_left > 0) --c.restarts_left;
      std::fprintf(err_, "launch: %s %s; restarting it\n", end.name.c_str(), end.how().c_str());
      launch(c);
      return;
    }
    std::fprintf(err_, "launch: %s %s\n", end.name.c_str(), end.how().c_str());
    if (stopping || result_.stopped) return;
    result_.failed = true;
    result_.first_failure = end.name;
    settling_ = true;
    settle_until_ = Clock::now() + seconds(o_.settle_s);
  }

  void terminate_all() {
    terminating_ = true;
    kill_at_ = Clock::now() + seconds(o_.grace_s);
    for (auto& c : children_)
      if (c->alive) signal_group(*c, SIGTERM);
  }

  void kill_all() {
    for (auto& c : children_)
      if (c->alive && !c->killed) {
        std::fprintf(err_, "launch: %s did not stop within %g s after SIGTERM: SIGKILL\n",
                     c->spec->name.c_str(), o_.grace_s);
        signal_group(*c, SIGKILL);
        c->killed = true;
      }
  }

  /// Its process group (it leads one), or the child alone if the group is not there yet.
  static void signal_group(const Child& c, int sig) {
    if (kill(-c.pid, sig) != 0) kill(c.pid, sig);
  }

  bool any_alive() const {
    for (const auto& c : children_)
      if (c->alive) return true;
    return false;
  }
  /// Whether a child other than a companion is alive.
  bool team_alive() const {
    for (const auto& c : children_)
      if (c->alive && !c->spec->companion) return true;
    return false;
  }
  bool any_stream() const {
    for (const Stream& s : streams_)
      if (s.fd >= 0) return true;
    return false;
  }
  static Clock::duration seconds(double s) {
    return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
  }

  const SuperviseOptions& o_;
  std::FILE* out_;
  std::FILE* err_;
  std::vector<std::unique_ptr<Child>> children_;
  std::vector<Stream> streams_;  // of every child started, restarts included
  SuperviseResult result_;
  bool settling_ = false, terminating_ = false;
  Clock::time_point settle_until_, kill_at_, drain_until_ = Clock::time_point::max();
};

}  // namespace

std::string ChildEnd::how() const {
  if (signal == 0) return "exited with status " + std::to_string(status);
  return "was killed by signal " + std::to_string(signal) + " (" + signal_name(signal) + ")";
}

SuperviseResult supervise(const std::vector<ChildSpec>& children, const SuperviseOptions& options,
                          std::FILE* out, std::FILE* err) {
  Supervisor s(options, out, err);
  for (const ChildSpec& c : children) s.start(c);
  return s.run();
}

}  // namespace cohort
