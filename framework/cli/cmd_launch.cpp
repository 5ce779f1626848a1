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
#include "framework/cli/dds_run.h"
#include "framework/cli/graph_args.h"
#include "framework/cli/load.h"
#include "framework/cli/plugins.h"
#include "framework/cli/processes.h"
#include "framework/cli/run_support.h"
#include "framework/cli/supervisor.h"
#include "framework/record/mcap_merge.h"

namespace cohort {
namespace {

struct LaunchArgs : GraphArgs {
  unsigned domain = 0;
  std::string network;
  std::string record;                 ///< the whole team's topics to one MCAP file
  std::string record_dir;             ///< each process records its own topics to DIR/<process>.mcap
  std::string topics;                 ///< with --record or --record-dir: globs of topics to record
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

/// `cohort record OUT` on the team's domain: the recording of a wall-clock team, taken from the
/// network like any recorder's.
ChildSpec recorder_child(const LaunchArgs& a) {
  std::vector<std::string> v = {self_path(), "record", a.record, "--domain", std::to_string(a.domain)};
  if (!a.network.empty()) v.insert(v.end(), {"--network", a.network});
  if (!a.topics.empty()) v.insert(v.end(), {"--topics", a.topics});
  if (a.quiet) v.push_back("--quiet");
  ChildSpec c{"record", v, 0};
  c.companion = true;
  return c;
}

/// Where the processes of a lockstep team record their own topics for --record: next to OUT.
std::string parts_dir(const LaunchArgs& a) {
  return a.record + ".parts";
}

/// Merges the recordings of the processes in `here` from parts_dir into a.record, then removes
/// them; false, printed, when that fails (the parts are kept then).
bool merge_parts(const LaunchArgs& a, const std::vector<std::string>& here) {
  std::vector<std::string> parts;
  for (const std::string& name : here) {
    const std::string p = (std::filesystem::path(parts_dir(a)) / (name + ".mcap")).string();
    if (std::filesystem::exists(p)) parts.push_back(p);
  }
  if (parts.empty()) {
    std::fprintf(stderr, "cohort launch: error: no process recorded anything for %s\n", a.record.c_str());
    return false;
  }
  try {
    const record::MergeSummary s = record::merge_recordings(parts, a.record);
    for (const std::string& w : s.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
    if (!a.quiet)
      std::fprintf(stderr, "launch: recorded %llu messages on %zu channels of %zu processes to %s\n",
                   static_cast<unsigned long long>(s.messages), s.channels, parts.size(), a.record.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cohort launch: error: %s (the processes' recordings are kept in %s)\n", e.what(),
                 parts_dir(a).c_str());
    return false;
  }
  std::error_code ec;
  std::filesystem::remove_all(parts_dir(a), ec);
  if (!a.skip.empty())
    std::fprintf(
        stderr, "note: %s lacks the topics of %s, which ran elsewhere (cohort merge adds their recordings)\n",
        a.record.c_str(), joined(a.skip).c_str());
  return true;
}

/// The --record and --record-dir options made consistent, with the directory created; false,
/// printed, on a mistake. On the simulated clock --record becomes a record_dir of parts.
bool plan_recording(LaunchArgs& a, bool simulated) {
  if (!a.record.empty() && !a.record_dir.empty()) {
    std::fprintf(stderr, "cohort launch: error: --record and --record-dir: give one of them\n");
    return false;
  }
  if (!a.record.empty() && simulated) a.record_dir = parts_dir(a);
  if (a.record_dir.empty()) return true;
  std::error_code ec;
  std::filesystem::create_directories(a.record_dir, ec);
  if (ec) {
    std::fprintf(stderr, "cohort launch: error: cannot create %s: %s\n", a.record_dir.c_str(),
                 ec.message().c_str());
    return false;
  }
  return true;
}

/// One child per process in `here` (`a` as plan_recording() left it), after the recorder when
/// a wall-clock team records from the network.
std::vector<ChildSpec> children_of(const LaunchArgs& a, const std::vector<std::string>& here,
                                   std::map<std::string, int>& restarts, bool simulated) {
  std::vector<ChildSpec> children;
  if (!a.record.empty() && !simulated) children.push_back(recorder_child(a));
  for (const std::string& name : here)
    children.push_back({name, run_argv(a, name), restarts.count(name) ? restarts[name] : 0});
  return children;
}

int launch(LaunchArgs a, const Registry& reg) {
  const StopOnSignal signals;
  LoadOptions opts = load_options(a);
  opts.external = dds_external_channels(a.graph, reg);  // what each `cohort run --process` reads
  const auto spec = load_or_report(a.graph, reg, opts);
  if (!spec) return kBadInput;
  const bool simulated = spec->clock.mode == ClockMode::Simulated;
  const std::vector<std::string> names = process_list(*spec);
  std::map<std::string, int> restarts;
  if (!read_restarts(a, names, simulated, restarts)) return kBadInput;
  std::vector<std::string> here;
  if (!without_skipped(a, names, here)) return kBadInput;
  if (!plan_recording(a, simulated)) return kBadInput;
  const std::vector<ChildSpec> children = children_of(a, here, restarts, simulated);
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
  const bool recorded = a.record.empty() || !simulated || merge_parts(a, here);
  bool any_failed = false;
  for (const ChildEnd& e : r.ends) any_failed = any_failed || e.failed();
  if (r.failed) {
    std::fprintf(stderr, "launch: failed: %s failed first\n", r.first_failure.c_str());
    return kFailure;
  }
  if (any_failed || !recorded) return kFailure;
  if (!a.quiet) std::fprintf(stderr, "launch: every process %s\n", r.stopped ? "stopped" : "finished");
  return kOk;
}

}  // namespace

void add_launch_command(CLI::App& app, const Registry& reg, int& exit_code) {
  auto a = std::make_shared<LaunchArgs>();
  CLI::App* cmd = app.add_subcommand("launch",
                                     "Run each process of a graph split by its `process:` tags as its own OS "
                                     "process (cohort run --process)");
  add_graph_options(*cmd, *a);
  cmd->add_option("--domain", a->domain, "DDS domain id (default 0)")->check(CLI::Range(0, 232));
  cmd->add_option("--network", a->network, "use this network interface instead of loopback");
  cmd->add_option("--record", a->record,
                  "record the team's topics to this MCAP file (the processes' own recordings merged on the "
                  "simulated clock, `cohort record` on the network on the wall clock)");
  cmd->add_option("--record-dir", a->record_dir, "each process records its own topics to DIR/<process>.mcap");
  cmd->add_option("--topics", a->topics,
                  "with --record or --record-dir: comma-separated globs of topics to record");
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
