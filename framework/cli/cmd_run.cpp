// cohort run GRAPH: build the graph, run it, report.
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>

#include "framework/cli/commands.h"
#include "framework/cli/load.h"
#include "framework/cli/progress.h"
#include "framework/cli/run_support.h"
#include "framework/exec/executor.h"
#include "framework/record/run_metadata.h"

namespace cohort {
namespace {

std::atomic<bool> g_stop{false};
extern "C" void on_signal(int) {
  g_stop.store(true);
}

struct RunArgs {
  std::string graph;
  std::vector<std::string> sets;
  double duration = 0;
  long long seed = -1;
  bool realtime = false, quiet = false, profile = false;
  std::string trace;
  std::string record;  ///< MCAP file to write
  std::string topics;  ///< comma-separated globs of topics to record
};

/// Writes every published sample as one JSON line: {"t":..,"topic":..,"msg":{..}}.
class Tracer {
 public:
  Tracer(Executor& ex, const std::string& path) : out_(path, std::ios::binary) {
    if (!out_) throw std::runtime_error("cannot write trace file '" + path + "'");
    for (std::size_t i = 0; i < ex.topics().size(); ++i)
      ex.on_publish(static_cast<int>(i), [this](const Topic& t, const Slot& s) {
        line_.clear();
        char head[64];
        std::snprintf(head, sizeof head, "{\"t\":%.9f,\"topic\":", static_cast<double>(s.stamp_ns) * 1e-9);
        line_ += head;
        append_json_string(line_, t.name);
        line_ += ",\"msg\":";
        t.type->to_json(s.data, line_);
        line_ += "}\n";
        out_.write(line_.data(), static_cast<std::streamsize>(line_.size()));
      });
  }
  bool ok() { return static_cast<bool>(out_.flush()); }

 private:
  std::ofstream out_;
  std::string line_;
};

int run(const RunArgs& a, const Registry& reg) {
  // From the start, so that a signal during set-up also ends the run cleanly.
  g_stop = false;
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  LoadOptions opts;
  opts.overrides = a.sets;
  if (a.duration > 0) opts.duration_s = a.duration;
  if (a.seed >= 0) opts.seed = static_cast<std::uint64_t>(a.seed);
  auto spec = load_or_report(a.graph, reg, opts);
  if (!spec) return kBadInput;

  Executor ex(*spec, reg);
  ex.set_profiling(a.profile);
  std::unique_ptr<Tracer> tracer;
  if (!a.trace.empty()) tracer = std::make_unique<Tracer>(ex, a.trace);
  std::unique_ptr<record::RunRecording> recording;
  if (!a.record.empty()) {
    try {
      recording = record_topics(a.record, a.topics,
                                record::run_metadata(spec->file, spec->source_text, spec->clock.seed,
                                                     overrides_of(a.sets, a.duration)),
                                ex);
    } catch (const std::invalid_argument& e) {
      std::cerr << "cohort: error: " << e.what() << "\n";
      return kBadInput;
    } catch (const std::exception& e) {
      std::cerr << "cohort: error: cannot record to '" << a.record << "': " << e.what() << "\n";
      return kFailure;
    }
  }

  const bool simulated = spec->clock.mode == ClockMode::Simulated;
  Progress progress(spec->clock.duration_s, isatty(STDERR_FILENO) != 0);
  RunOptions ro;
  ro.realtime = a.realtime;
  ro.stop = &g_stop;
  if (!a.quiet && simulated) ro.progress = [&](double s, double w) { progress.update(s, w); };

  RunResult r;
  try {
    r = ex.run(ro);
  } catch (const std::exception& e) {
    std::cerr << "cohort: error: " << e.what() << "\n";
    if (recording) recording->finish(stderr, a.quiet);  // keep what was recorded up to the failure
    return kFailure;
  }
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  if (!a.quiet && simulated) progress.finish(r.sim_s, r.wall_s);

  if (recording && !recording->finish(stderr, a.quiet)) return kFailure;
  if (tracer && !tracer->ok()) {
    std::cerr << "cohort: error: writing the trace failed\n";
    return kFailure;
  }
  if (!a.quiet) {
    std::fprintf(stderr, "%s: %.3f s %s in %.3f s wall (x%.1f real time), %llu ticks%s\n", a.graph.c_str(),
                 r.sim_s, simulated ? "simulated" : "on the wall clock", r.wall_s,
                 r.wall_s > 0 ? r.sim_s / r.wall_s : 0.0, static_cast<unsigned long long>(r.ticks),
                 r.stopped ? " (stopped)" : "");
    if (r.late_ticks)
      std::fprintf(stderr, "warning: %llu ticks were skipped because steps overran the wall clock\n",
                   static_cast<unsigned long long>(r.late_ticks));
  }
  // Warnings counted by components, even with --quiet: they mean something went wrong.
  print_warnings(ex);
  if (a.profile) {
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
  cmd->add_flag("--realtime", a->realtime, "pace a simulated run to wall time");
  cmd->add_flag("--quiet,-q", a->quiet, "print nothing but errors and warnings");
  cmd->add_flag("--profile", a->profile, "measure and print the time spent in each component");
  cmd->add_option("--trace", a->trace, "write every published sample to FILE as JSON lines");
  cmd->add_option("--record", a->record,
                  "record the run to FILE.mcap (CDR messages, omgidl schemas, lz4 chunks)");
  cmd->add_option("--topics", a->topics,
                  "with --record: comma-separated globs of topics to record (default all)");
  cmd->callback([a, &reg, &exit_code] { exit_code = run(*a, reg); });
}

}  // namespace cohort
