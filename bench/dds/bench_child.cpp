#include "bench/dds/bench_child.h"

#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

namespace cohort::bench {

unsigned bench_domain(unsigned offset) {
  return 1 + (static_cast<unsigned>(getpid()) + offset) % 230;
}

dds::DdsOptions bench_options(unsigned domain) {
  dds::DdsOptions o;
  o.domain = domain;
  return o;
}

BenchChild::BenchChild(const std::vector<std::string>& args) {
  int in[2], out[2];
  if (pipe(in) != 0 || pipe(out) != 0) return;
  pid_ = fork();
  if (pid_ == 0) {
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    dup2(in[0], 0);
    dup2(out[1], 1);
    close(in[1]);
    close(out[0]);
    std::vector<char*> argv = {const_cast<char*>("dds_bench")};
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv("/proc/self/exe", argv.data());
    _exit(127);
  }
  close(in[0]);
  close(out[1]);
  to_ = in[1];
  from_ = out[0];
}

BenchChild::~BenchChild() {
  if (to_ >= 0) close(to_);
  if (from_ >= 0) close(from_);
  if (pid_ <= 0) return;
  kill(pid_, SIGKILL);
  waitpid(pid_, nullptr, 0);
}

std::string BenchChild::ask(const std::string& line) {
  const std::string l = line + "\n";
  if (write(to_, l.data(), l.size()) != static_cast<ssize_t>(l.size())) return "";
  std::string answer;
  char c;
  while (read(from_, &c, 1) == 1 && c != '\n') answer += c;
  return answer;
}

}  // namespace cohort::bench
