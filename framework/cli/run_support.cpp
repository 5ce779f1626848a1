#include "framework/cli/run_support.h"

#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <stdexcept>

#include "framework/cli/commands.h"
#include "framework/cli/progress.h"

namespace cohort {

namespace {
std::atomic<bool> g_stop{false};
extern "C" void on_stop_signal(int) {
  g_stop.store(true);
}
}  // namespace

StopOnSignal::StopOnSignal() {
  g_stop.store(false);
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
}

StopOnSignal::~StopOnSignal() {
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
}

const std::atomic<bool>* StopOnSignal::flag() const {
  return &g_stop;
}

void StopOnSignal::request() const {
  g_stop.store(true);
}

std::map<std::string, std::string> overrides_of(const std::vector<std::string>& sets, double duration_s) {
  std::map<std::string, std::string> m;
  for (const auto& s : sets) {
    const auto eq = s.find('=');
    if (eq != std::string::npos) m[s.substr(0, eq)] = s.substr(eq + 1);
  }
  if (duration_s > 0) m["clock.duration"] = std::to_string(duration_s);
  return m;
}

std::unique_ptr<record::RunRecording> start_recording(const std::string& path, const std::string& topics,
                                                      const record::Metadata& run, Executor& ex,
                                                      const char* command, int& exit_code) {
  const record::TopicFilter filter(topics);
  std::size_t matching = 0;
  for (const Topic& t : ex.topics()) matching += filter.matches(t.name) ? 1 : 0;
  if (matching == 0) {
    std::fprintf(stderr, "%s: error: --topics '%s' matches no topic of the graph\n", command, topics.c_str());
    exit_code = kBadInput;
    return nullptr;
  }
  std::unique_ptr<record::RunRecording> rec;
  try {
    rec = std::make_unique<record::RunRecording>(path, run, ex.spec().clock.mode == ClockMode::Wall);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: error: cannot record to '%s': %s\n", command, path.c_str(), e.what());
    exit_code = kFailure;
    return nullptr;
  }
  ex.subscribe(*rec, [&](const Topic& t) { return filter.matches(t.name); });
  return rec;
}

std::optional<RunResult> run_graph(Executor& ex, RunOptions options, const RunDisplay& display,
                                   record::RunRecording* recording) {
  Progress progress(display.total_s, isatty(STDERR_FILENO) != 0);
  if (display.progress) options.progress = [&](double s, double w) { progress.update(s, w); };
  RunResult r;
  try {
    r = ex.run(options);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: error: %s\n", display.command, e.what());
    if (recording) recording->finish(stderr, display.quiet);  // keep what was recorded
    return std::nullopt;
  }
  if (display.progress) progress.finish(r.sim_s, r.wall_s);
  return r;
}

void print_warnings(const Executor& ex) {
  for (std::size_t i = 0; i < ex.size(); ++i)
    for (const auto& w : ex.context(i).warnings())
      std::fprintf(stderr, "warning: %s: %s (x%llu, first at %.3f s)\n", ex.name(i).c_str(), w.what,
                   static_cast<unsigned long long>(w.count), static_cast<double>(w.first_ns) * 1e-9);
}

}  // namespace cohort
