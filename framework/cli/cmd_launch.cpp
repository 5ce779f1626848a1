// cohort launch GRAPH: one `cohort run GRAPH --process P` per process of the graph (its
// `process:` tags; untagged components are the process "main"), run as one (framework/cli/supervisor.h).
#include <unistd.h>

#include <algorithm>
#include <climits>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>

#include "framework/cli/commands.h"
#include "framework/cli/load.h"
#include "framework/cli/plugins.h"
#include "framework/cli/processes.h"
#include "framework/cli/run_support.h"
#include "framework/cli/supervisor.h"

namespace cohort {
namespace {

struct LaunchArgs {
  std::string graph;
  std::vector<std::string> sets;
  double duration = 0;
  long long seed = -1;
  unsigned domain = 0;
  std::string network;
  std::string record_dir;             ///< each process records its own topics to DIR/<process>.mcap
  std::string topics;                 ///< with --record-dir: globs of topics to record
  std::vector<std::string> restarts;  ///< NAME or NAME=N
  std::vector<std::string> skip;      ///< processes that run elsewhere
  double rate = 0;
  bool realtime = false, quiet = false;
  double peer_timeout = 30;
  double grace = 5;
};

/// After one process of a lockstep run failed for good, the time its peers get to notice (within
/// the liveliness lease and the loss grace) and to say so themselves before they get SIGTERM.
constexpr double kLockstepSettleS = 3.0;

std::string self_path() {
  char buf[PATH_MAX];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) return "cohort";
  return std::string(buf, static_cast<std::size_t>(n));
}

/// The command line of `cohort run` for process `name`.
std::vector<std::string> run_argv(const LaunchArgs& a, const std::string& name) {
  std::vector<std::string> v = {self_path(), "run", a.graph, "--process", name};
  if (const PluginHost* host = plugin_host())
    for (const std::string& p : host->loaded()) v.insert(v.end(), {"--plugin", p});
  for (const std::string& s : a.sets) v.insert(v.end(), {"--set", s});
  if (a.duration > 0) v.insert(v.end(), {"--duration", std::to_string(a.duration)});
  if (a.seed >= 0) v.insert(v.end(), {"--seed", std::to_string(a.seed)});
  v.insert(v.end(), {"--domain", std::to_string(a.domain)});
  if (!a.network.empty()) v.insert(v.end(), {"--network", a.network});
  if (!a.record_dir.empty()) {
    v.insert(v.end(), {"--record", (std::filesystem::path(a.record_dir) / (name + ".mcap")).string()});
    if (!a.topics.empty()) v.insert(v.end(), {"--topics", a.topics});
  }
  if (a.realtime) v.push_back("--realtime");
  if (a.rate > 0) v.insert(v.end(), {"--rate", std::to_string(a.rate)});
  if (a.quiet) v.push_back("--quiet");
  v.insert(v.end(), {"--peer-timeout", std::to_string(a.peer_timeout)});
  return v;
}

/// --restart NAME[=N] as process -> restarts (negative: always); false, printed, on a mistake.
bool read_restarts(const LaunchArgs& a, const std::vector<std::string>& names, bool simulated,
                   std::map<std::string, int>& out) {
  for (const std::string& r : a.restarts) {
    const std::size_t eq = r.find('=');
    const std::string name = r.substr(0, eq);
    int n = -1;
    if (eq != std::string::npos) {
      char* end = nullptr;
      const long v = std::strtol(r.c_str() + eq + 1, &end, 10);
      if (end == r.c_str() + eq + 1 || *end != '\0' || v < 0 || v > 1000000) {
        std::fprintf(stderr, "cohort launch: error: --restart %s: expected NAME or NAME=N (N >= 0)\n",
                     r.c_str());
        return false;
      }
      n = static_cast<int>(v);
    }
    bool known = false;
    for (const std::string& p : names) known = known || p == name;
    if (!known) {
      std::fprintf(stderr, "cohort launch: error: --restart %s: %s has no process '%s'; its processes: %s\n",
                   r.c_str(), a.graph.c_str(), name.c_str(), joined(names).c_str());
      return false;
    }
    if (simulated) {
      std::fprintf(
          stderr,
          "cohort launch: error: --restart %s: on the simulated clock the processes run in lockstep, "
          "and a restarted process cannot rejoin a run whose state it lost; restarts need the wall "
          "clock (--set clock.mode=wall)\n",
          r.c_str());
      return false;
    }
    out[name] = n;
  }
  return true;
}

/// The processes to start here: `names` without --skip; false, printed, for a name the graph does
/// not have.
bool without_skipped(const LaunchArgs& a, const std::vector<std::string>& names,
                     std::vector<std::string>& here) {
  for (const std::string& s : a.skip)
    if (std::find(names.begin(), names.end(), s) == names.end()) {
      std::fprintf(stderr, "cohort launch: error: --skip %s: %s has no process '%s'; its processes: %s\n",
                   s.c_str(), a.graph.c_str(), s.c_str(), joined(names).c_str());
      return false;
    }
  for (const std::string& n : names)
    if (std::find(a.skip.begin(), a.skip.end(), n) == a.skip.end()) here.push_back(n);
  return true;
}

int launch(const LaunchArgs& a, const Registry& reg) {
  const StopOnSignal signals;
  LoadOptions opts;
  opts.overrides = a.sets;
  if (a.duration > 0) opts.duration_s = a.duration;
  if (a.seed >= 0) opts.seed = static_cast<std::uint64_t>(a.seed);
  const auto spec = load_or_report(a.graph, reg, opts);
  if (!spec) return kBadInput;
  const bool simulated = spec->clock.mode == ClockMode::Simulated;
  const std::vector<std::string> names = process_list(*spec);
  std::map<std::string, int> restarts;
  if (!read_restarts(a, names, simulated, restarts)) return kBadInput;
  std::vector<std::string> here;
  if (!without_skipped(a, names, here)) return kBadInput;
  if (!a.record_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(a.record_dir, ec);
    if (ec) {
      std::fprintf(stderr, "cohort launch: error: cannot create %s: %s\n", a.record_dir.c_str(),
                   ec.message().c_str());
      return kFailure;
    }
  }
  std::vector<ChildSpec> children;
  for (const std::string& name : here)
    children.push_back({name, run_argv(a, name), restarts.count(name) ? restarts[name] : 0});
  if (!a.quiet)
    std::fprintf(stderr, "launch: %zu processes (%s) of %s, %s, DDS domain %u\n", here.size(),
                 joined(here).c_str(), a.graph.c_str(),
                 simulated ? "in lockstep on the simulated clock" : "on the wall clock", a.domain);
  SuperviseOptions so;
  so.stop = signals.flag();
  so.settle_s = simulated ? kLockstepSettleS : 0;
  so.grace_s = a.grace;
  SuperviseResult r;
  try {
    r = supervise(children, so, stdout, stderr);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cohort launch: error: %s\n", e.what());
    return kFailure;
  }
  bool any_failed = false;
  for (const ChildEnd& e : r.ends) any_failed = any_failed || e.failed();
  if (r.failed) {
    std::fprintf(stderr, "launch: failed: %s failed first\n", r.first_failure.c_str());
    return kFailure;
  }
  if (any_failed) return kFailure;
  if (!a.quiet) std::fprintf(stderr, "launch: every process %s\n", r.stopped ? "stopped" : "finished");
  return kOk;
}

}  // namespace

void add_launch_command(CLI::App& app, const Registry& reg, int& exit_code) {
  auto a = std::make_shared<LaunchArgs>();
  CLI::App* cmd = app.add_subcommand("launch",
                                     "Run each process of a graph split by its `process:` tags as its own OS "
                                     "process (cohort run --process)");
  cmd->add_option("graph", a->graph, "graph file (YAML)")->required();
  cmd->add_option("--set", a->sets,
                  "override a parameter: component.param=value (or clock.key=value); repeatable")
      ->allow_extra_args(false);
  cmd->add_option("--duration", a->duration, "simulated seconds to run (replaces clock.duration)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--seed", a->seed, "graph seed (replaces clock.seed)")->check(CLI::NonNegativeNumber);
  cmd->add_option("--domain", a->domain, "DDS domain id (default 0)")->check(CLI::Range(0, 232));
  cmd->add_option("--network", a->network, "use this network interface instead of loopback");
  cmd->add_option("--record-dir", a->record_dir, "each process records its own topics to DIR/<process>.mcap");
  cmd->add_option("--topics", a->topics, "with --record-dir: comma-separated globs of topics to record");
  cmd->add_option(
         "--restart", a->restarts,
         "restart process NAME when it fails, at most N times (default: every time); wall clock only; "
         "repeatable")
      ->allow_extra_args(false);
  cmd->add_option("--skip", a->skip, "a process not to start here (it runs elsewhere); repeatable")
      ->allow_extra_args(false);
  cmd->add_option("--rate", a->rate,
                  "pace a simulated run: simulated seconds per wall second (0: as fast as possible)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--realtime", a->realtime, "pace a simulated run to wall time (--rate 1)");
  cmd->add_flag("--quiet,-q", a->quiet, "print nothing but errors and warnings");
  cmd->add_option("--peer-timeout", a->peer_timeout,
                  "seconds the processes wait for each other before the run")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--grace", a->grace,
                  "seconds a process may take to stop after SIGTERM before SIGKILL (default 5)")
      ->check(CLI::PositiveNumber);
  cmd->callback([a, &reg, &exit_code] { exit_code = launch(*a, reg); });
}

}  // namespace cohort
