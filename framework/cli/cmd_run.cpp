// cohort run GRAPH: build the graph, run it, report.
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>

#include "framework/cli/commands.h"
#include "framework/cli/dds_run.h"
#include "framework/cli/graph_args.h"
#include "framework/cli/live_run.h"
#include "framework/cli/load.h"
#include "framework/cli/lockstep_run.h"
#include "framework/cli/plugins.h"
#include "framework/cli/processes.h"
#include "framework/cli/run_support.h"
#include "framework/cli/wall_peers.h"
#include "framework/dds/run_announcement.h"
#include "framework/exec/executor.h"
#include "framework/exec/tracer.h"
#include "framework/record/run_metadata.h"

namespace cohort {
namespace {

struct RunArgs : GraphArgs {
  double rate = 0;  ///< simulated seconds per wall second; 0 = as fast as possible
  bool realtime = false, quiet = false, profile = false;
  std::string trace;
  std::string record;        ///< MCAP file to write
  std::string topics;        ///< comma-separated globs of topics to record
  LiveArgs live;             ///< --live
  DdsRunArgs dds;            ///< --dds, --domain, --network
  std::string process;       ///< --process: run this process of the split graph
  double peer_timeout = 30;  ///< --peer-timeout [s]
};

void print_profile(const Executor& ex) {
  std::fprintf(stderr, "%-28s %-16s %10s %12s %10s\n", "component", "type", "steps", "mean step", "share");
  double total = 0;
  for (std::size_t i = 0; i < ex.size(); ++i) total += ex.stats(i).step_seconds;
  for (std::size_t i = 0; i < ex.size(); ++i) {
    const auto& st = ex.stats(i);
    std::fprintf(stderr, "%-28s %-16s %10llu %9.2f us %9.1f%%\n", ex.name(i).c_str(),
                 ex.schema(i).type.c_str(), static_cast<unsigned long long>(st.steps),
                 st.steps ? st.step_seconds / st.steps * 1e6 : 0.0,
                 total > 0 ? 100 * st.step_seconds / total : 0.0);
  }
}

void print_summary(const RunArgs& a, const RunResult& r, bool simulated) {
  const std::string what = a.process.empty() ? a.graph : a.graph + " [" + a.process + "]";
  std::fprintf(stderr, "%s: %.3f s %s in %.3f s wall (x%.1f real time), %llu ticks%s\n", what.c_str(),
               r.sim_s, simulated ? "simulated" : "on the wall clock", r.wall_s,
               r.wall_s > 0 ? r.sim_s / r.wall_s : 0.0, static_cast<unsigned long long>(r.ticks),
               r.stopped ? " (stopped)" : "");
  if (r.late_ticks)
    std::fprintf(stderr, "warning: %llu ticks were skipped because steps overran the wall clock\n",
                 static_cast<unsigned long long>(r.late_ticks));
}

/// What the live graph counts as dropped besides the live clients: the recorder's queue, DDS.
LiveGraphExtras live_extras(const Executor& ex, const record::RunRecording* recording, const DdsBridge* dds) {
  LiveGraphExtras x;
  if (recording)
    x.drops.push_back(
        [recording](std::vector<std::uint64_t>& by_topic) { recording->add_dropped(by_topic); });
  if (dds)
    x.drops.push_back([dds, &ex](std::vector<std::uint64_t>& by_topic) { dds->add_dropped(ex, by_topic); });
  return x;
}

/// The command-line mistakes the parser cannot see; prints them and returns false.
bool arguments_agree(const RunArgs& a) {
  if (!a.process.empty() && a.dds.on) {
    std::fprintf(stderr, "cohort run: error: --process carries its channels over DDS itself; drop --dds\n");
    return false;
  }
  if (a.process.empty() && !a.dds.on && a.dds.placed()) {
    std::fprintf(stderr, "cohort run: error: --domain and --network need --dds or --process\n");
    return false;
  }
  return true;
}

/// A split graph's own `external:` channels come from DDS writers outside the run: on the wall
/// clock the bridge reads them; in lockstep nothing could say when their next sample is due, so
/// such a graph is refused there (printed).
bool external_channels_fed(const RunArgs& a, const GraphSpec& whole) {
  if (a.process.empty() || whole.external.empty() || whole.clock.mode == ClockMode::Wall) return true;
  std::fprintf(stderr,
               "%s: error: external channels (%s) of a graph split into processes are read from DDS on the "
               "wall clock only: a lockstep run cannot know when a writer outside it sends (--set "
               "clock.mode=wall)\n",
               a.graph.c_str(), whole.external.front().topic.c_str());
  return false;
}

/// The DDS side of the run: with --dds, or with --process on the wall clock, the bridge
/// (latest-value topics, each process paced by itself); with --process on the simulated clock,
/// lockstep. False, printed, when Cyclone refuses.
bool connect(const RunArgs& a, const GraphSpec& whole, const Registry& reg, Executor& ex,
             const StopOnSignal& signals, std::unique_ptr<DdsBridge>& bridge,
             std::unique_ptr<SplitProcess>& split) {
  try {
    const bool wall = whole.clock.mode == ClockMode::Wall;
    if (a.dds.on || (!a.process.empty() && wall)) {
      bridge = std::make_unique<DdsBridge>(a.dds, a.process, ex, whole, a.quiet);
      bridge->announce(run_announcement(whole, overrides_of(a.sets, a.duration), a.process));
    }
    if (!a.process.empty() && wall)
      split = std::make_unique<WallPeers>(a.dds, whole, a.process, reg, signals);
    if (!a.process.empty() && !wall)
      split = std::make_unique<LockstepRun>(a.dds, whole, a.process, reg, ex, signals);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cohort: error: %s\n", e.what());
    return false;
  }
  return true;
}

/// The start barrier of a process of a split run; false, printed (and the recording closed), when
/// it fails. A stop meanwhile is not a failure: the run then ends at once.
bool start_split(SplitProcess& split, double timeout_s, record::RunRecording* recording, bool quiet) {
  try {
    split.start(timeout_s);
    return true;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cohort: error: %s\n", e.what());
    split.finish(dds::RunState::Failed);
    if (recording) recording->finish(stderr, quiet);
    return false;
  }
}

record::Metadata metadata_of(const RunArgs& a, const GraphSpec& spec) {
  record::Metadata m =
      record::run_metadata(spec.file, spec.source_text, spec.clock.seed, overrides_of(a.sets, a.duration));
  if (!a.process.empty()) m.entries["process"] = a.process;
  add_plugin_metadata(m.entries);
  return m;
}

int run(const RunArgs& a, const Registry& reg) {
  // From the start, so that a signal during set-up also ends the run cleanly.
  const StopOnSignal signals;
  if (!arguments_agree(a)) return kBadInput;
  LoadOptions opts = load_options(a);
  if (a.dds.on || !a.process.empty()) opts.external = dds_external_channels(a.graph, reg);
  const auto whole = load_or_report(a.graph, reg, opts);
  if (!whole) return kBadInput;
  if (!external_channels_fed(a, *whole)) return kBadInput;
  auto spec = a.process.empty() ? whole : process_part(*whole, a.process, reg, "cohort run");
  if (!spec) return kBadInput;

  Executor ex(*spec, reg);
  ex.set_profiling(a.profile);
  std::unique_ptr<DdsBridge> dds;
  std::unique_ptr<SplitProcess> split;
  if (!connect(a, *whole, reg, ex, signals, dds, split)) return kFailure;
  std::unique_ptr<Tracer> tracer;
  if (!a.trace.empty()) {
    try {
      tracer = std::make_unique<Tracer>(a.trace);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "cohort: error: %s\n", e.what());
      return kFailure;
    }
    ex.subscribe(*tracer, [](const Topic&) { return true; });
  }
  std::unique_ptr<record::RunRecording> recording;
  if (!a.record.empty()) {
    int failed = kOk;
    recording = start_recording(a.record, a.topics, metadata_of(a, *spec), ex, "cohort", failed);
    if (!recording) return failed;
  }

  const bool simulated = spec->clock.mode == ClockMode::Simulated;
  RunOptions ro;
  ro.rate = a.realtime ? 1.0 : a.rate;
  ro.stop = signals.flag();
  std::unique_ptr<live::LiveSession> live;
  int live_failed = kOk;
  if (a.live.on() && !(live = start_live(a.live, ex, reg, ro, live_extras(ex, recording.get(), dds.get()),
                                         a.quiet, live_failed)))
    return live_failed;
  if (split && !start_split(*split, a.peer_timeout, recording.get(), a.quiet)) return kFailure;
  RunDisplay display;
  display.progress = !a.quiet && simulated;
  display.quiet = a.quiet;
  display.total_s = spec->clock.duration_s;
  const std::optional<RunResult> r = run_graph(ex, ro, display, recording.get());
  if (live) live->finish();
  if (split)
    split->finish(!r ? dds::RunState::Failed : r->stopped ? dds::RunState::Stopped : dds::RunState::Finished);
  if (!r) return kFailure;

  if (recording && !recording->finish(stderr, a.quiet)) return kFailure;
  if (tracer && !tracer->finish()) {
    std::cerr << "cohort: error: writing the trace failed\n";
    return kFailure;
  }
  if (!a.quiet) print_summary(a, *r, simulated);
  if (dds) dds->report(a.quiet);
  if (split) split->report(a.quiet, r->sim_s - r->start_s);
  // Warnings counted by components, even with --quiet: they mean something went wrong.
  print_warnings(ex);
  if (a.profile) print_profile(ex);
  return kOk;
}

}  // namespace

void add_run_command(CLI::App& app, const Registry& reg, int& exit_code) {
  auto a = std::make_shared<RunArgs>();
  CLI::App* cmd = app.add_subcommand("run", "Run a graph file");
  add_graph_options(*cmd, *a);
  cmd->add_option("--rate", a->rate,
                  "pace a simulated run: simulated seconds per wall second (default 0: as fast as possible)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--realtime", a->realtime, "pace a simulated run to wall time (--rate 1)");
  cmd->add_flag("--quiet,-q", a->quiet, "print nothing but errors and warnings");
  cmd->add_flag("--profile", a->profile, "measure and print the time spent in each component");
  cmd->add_option("--trace", a->trace, "write every published sample to FILE as JSON lines");
  cmd->add_option("--record", a->record,
                  "record the run to FILE.mcap (CDR messages, omgidl schemas, lz4 chunks)");
  cmd->add_option("--topics", a->topics,
                  "with --record: comma-separated globs of topics to record (default all)");
  add_live_options(cmd, a->live);
  add_dds_run_options(cmd, a->dds);
  cmd->add_option(
      "--process", a->process,
      "run one process of the graph split by its `process:` tags (untagged components: main), its "
      "connections to the others over DDS: in lockstep on the simulated clock, paced by itself on "
      "the wall clock");
  cmd->add_option(
         "--peer-timeout", a->peer_timeout,
         "with --process: seconds to wait for the other processes before the run starts (default 30)")
      ->check(CLI::PositiveNumber);
  cmd->callback([a, &reg, &exit_code] { exit_code = run(*a, reg); });
}

}  // namespace cohort
