// cohort run GRAPH: build the graph, run it, report.
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>

#include "framework/cli/commands.h"
#include "framework/cli/dds_run.h"
#include "framework/cli/live_run.h"
#include "framework/cli/load.h"
#include "framework/cli/run_support.h"
#include "framework/dds/run_announcement.h"
#include "framework/exec/executor.h"
#include "framework/exec/tracer.h"
#include "framework/record/run_metadata.h"

namespace cohort {
namespace {

struct RunArgs {
  std::string graph;
  std::vector<std::string> sets;
  double duration = 0;
  long long seed = -1;
  double rate = 0;  ///< simulated seconds per wall second; 0 = as fast as possible
  bool realtime = false, quiet = false, profile = false;
  std::string trace;
  std::string record;  ///< MCAP file to write
  std::string topics;  ///< comma-separated globs of topics to record
  LiveArgs live;       ///< --live
  DdsRunArgs dds;      ///< --dds, --domain, --network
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
  std::fprintf(stderr, "%s: %.3f s %s in %.3f s wall (x%.1f real time), %llu ticks%s\n", a.graph.c_str(),
               r.sim_s, simulated ? "simulated" : "on the wall clock", r.wall_s,
               r.wall_s > 0 ? r.sim_s / r.wall_s : 0.0, static_cast<unsigned long long>(r.ticks),
               r.stopped ? " (stopped)" : "");
  if (r.late_ticks)
    std::fprintf(stderr, "warning: %llu ticks were skipped because steps overran the wall clock\n",
                 static_cast<unsigned long long>(r.late_ticks));
}

int run(const RunArgs& a, const Registry& reg) {
  // From the start, so that a signal during set-up also ends the run cleanly.
  const StopOnSignal signals;
  LoadOptions opts;
  opts.overrides = a.sets;
  if (a.duration > 0) opts.duration_s = a.duration;
  if (a.seed >= 0) opts.seed = static_cast<std::uint64_t>(a.seed);
  if (a.dds.on) opts.external = dds_external_channels(a.graph, reg);
  auto spec = load_or_report(a.graph, reg, opts);
  if (!spec) return kBadInput;

  Executor ex(*spec, reg);
  ex.set_profiling(a.profile);
  std::unique_ptr<DdsBridge> dds;
  try {
    if (a.dds.on) {
      dds = std::make_unique<DdsBridge>(a.dds, ex, a.quiet);
      dds->announce(run_announcement(*spec, overrides_of(a.sets, a.duration), ""));
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cohort: error: %s\n", e.what());
    return kFailure;
  }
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
    recording = start_recording(a.record, a.topics,
                                record::run_metadata(spec->file, spec->source_text, spec->clock.seed,
                                                     overrides_of(a.sets, a.duration)),
                                ex, "cohort", failed);
    if (!recording) return failed;
  }

  const bool simulated = spec->clock.mode == ClockMode::Simulated;
  RunOptions ro;
  ro.rate = a.realtime ? 1.0 : a.rate;
  ro.stop = signals.flag();
  std::unique_ptr<LiveRun> live;
  int live_failed = kOk;
  if (a.live.on() && !(live = start_live(a.live, ex, ro, a.quiet, live_failed))) return live_failed;
  RunDisplay display;
  display.progress = !a.quiet && simulated;
  display.quiet = a.quiet;
  display.total_s = spec->clock.duration_s;
  const std::optional<RunResult> r = run_graph(ex, ro, display, recording.get());
  if (!r) return kFailure;

  if (recording && !recording->finish(stderr, a.quiet)) return kFailure;
  if (tracer && !tracer->finish()) {
    std::cerr << "cohort: error: writing the trace failed\n";
    return kFailure;
  }
  if (!a.quiet) print_summary(a, *r, simulated);
  if (dds) dds->report(a.quiet);
  // Warnings counted by components, even with --quiet: they mean something went wrong.
  print_warnings(ex);
  if (a.profile) print_profile(ex);
  return kOk;
}

}  // namespace

void add_run_command(CLI::App& app, const Registry& reg, int& exit_code) {
  auto a = std::make_shared<RunArgs>();
  CLI::App* cmd = app.add_subcommand("run", "Run a graph file");
  cmd->add_option("graph", a->graph, "graph file (YAML)")->required();
  cmd->add_option("--set", a->sets,
                  "override a parameter: component.param=value (or clock.key=value); repeatable")
      ->allow_extra_args(false);
  cmd->add_option("--duration", a->duration, "simulated seconds to run (replaces clock.duration)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--seed", a->seed, "graph seed (replaces clock.seed)")->check(CLI::NonNegativeNumber);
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
  cmd->callback([a, &reg, &exit_code] { exit_code = run(*a, reg); });
}

}  // namespace cohort
