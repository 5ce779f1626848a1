// cohort replay FILE: republishes a recording's channels paced by their recorded log times,
// into nothing (a dry replay) or into a graph (--graph G).
//
// Dry replay: the recording is read through the reader's time window (--start/--end, seeking by
// the chunk index) and the channel filter (--topics globs over topic names). Each message is
// released when wall time since the start reaches (log_time - first log_time) / rate; --rate 0
// releases them as fast as they can be read (useful in tests and to check counts). --loop starts
// over at the end until interrupted. At the end it prints, per channel, the count and the
// recorded and replayed time spans, and the worst lateness of a release against its due time.
//
// --graph G: G lists the channels it reads from a recording under `recorded:` and connects them
// like outputs (`{from: plant.states, to: estimator_1.team}`); it is loaded and validated with
// the recording's channels and schemas (a missing channel, a wrong type or an unlisted producer
// is a file:line:column error). The graph runs on its simulated clock (clock.step, seed, --set,
// --seed as in cohort run) from the recording's time origin, or from --start, to the end of the
// recording, or --end, or --duration seconds after the start, through the executor's run loop.
// A ReplaySource (framework/record/replay_source.h), registered with the executor, provides the
// graph's external channels: an input reads the latest recorded sample at or before the tick,
// as live; a recorded producer steps like a component with direct feedthrough, so a consumer
// without feedthrough reads the sample before the tick (framework/core/io.h). --rate R paces
// simulated time to wall time at R (1 = the recorded pace, 0 = as fast as possible); the outputs
// do not depend on it.
// --topics restricts the channels fed: a listed channel left out feeds nothing, and its inputs
// read "nothing published", as if its producer had fallen silent. --loop is refused with a
// graph: a graph's state does not rewind with the recording. --record OUT records the graph's
// own outputs as cohort run --record does (deterministic: the same recording, graph and seed
// give the same file, byte for byte).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "framework/cli/commands.h"
#include "framework/cli/load.h"
#include "framework/cli/run_support.h"
#include "framework/exec/executor.h"
#include "framework/exec/pacer.h"
#include "framework/record/mcap_reader.h"
#include "framework/record/open_or_report.h"
#include "framework/record/replay_source.h"
#include "framework/record/run_metadata.h"
#include "framework/record/run_recording.h"

namespace cohort {
namespace {

struct ReplayArgs {
  std::string file;
  double rate = 1.0;  ///< speed factor; 0 = as fast as possible
  double start = 0;   ///< [s] from the recording's first message
  double end = -1;    ///< [s] from the recording's first message; < 0 = to the end
  bool loop = false;
  std::string topics;  ///< comma-separated globs
  std::string graph;
  // With --graph only:
  std::vector<std::string> sets;
  long long seed = -1;
  double duration = 0;  ///< [s] after the start; 0 = to --end or the end of the recording
  std::string record;   ///< MCAP file for the graph's outputs
  std::string record_topics;
  bool quiet = false;
};

constexpr const char* kCommand = "cohort replay";

struct ChannelCount {
  std::uint64_t count = 0;
  std::uint64_t first_ns = 0, last_ns = 0;  // recorded log times [ns]
};

std::string seconds(std::int64_t ns) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6f", static_cast<double>(ns) * 1e-9);
  return b;
}

/// The replayed window in graph time [ns] (log time minus the origin).
struct Window {
  std::int64_t start_ns = 0, end_ns = 0;
};

std::optional<Window> window_of(const ReplayArgs& a, const record::McapReader& reader, std::uint64_t origin) {
  Window w;
  w.start_ns = std::llround(a.start * 1e9);
  const std::uint64_t last = reader.statistics().message_end_time;
  w.end_ns = last >= origin ? static_cast<std::int64_t>(last - origin) : 0;
  if (a.end >= 0) w.end_ns = std::llround(a.end * 1e9);
  if (a.duration > 0)
    w.end_ns = std::min<std::int64_t>(w.end_ns, w.start_ns + std::llround(a.duration * 1e9));
  if (w.start_ns > w.end_ns) {
    std::fprintf(stderr, "%s: error: --start %g s is after the end of %s (%s s)\n", kCommand, a.start,
                 a.file.c_str(), seconds(w.end_ns).c_str());
    return std::nullopt;
  }
  return w;
}

/// Loads G with the recording as the provider of its external channels, and checks that it can
/// be replayed: it reads some, on a simulated clock.
std::optional<GraphSpec> load_replay_graph(const ReplayArgs& a, const Registry& reg,
                                           const record::McapReader& reader) {
  LoadOptions opts;
  opts.overrides = a.sets;
  if (a.seed >= 0) opts.seed = static_cast<std::uint64_t>(a.seed);
  opts.external = channels_of(reader, a.file);
  auto spec = load_or_report(a.graph, reg, opts);
  if (!spec) return std::nullopt;
  if (spec->external.empty()) {
    std::fprintf(stderr,
                 "%s: error: %s lists no channels under 'external:', so the recording feeds nothing; run it "
                 "with cohort run\n",
                 kCommand, a.graph.c_str());
    return std::nullopt;
  }
  if (spec->clock.mode != ClockMode::Simulated) {
    std::fprintf(
        stderr,
        "%s: error: %s: a replay runs the graph on its simulated clock (clock.mode: simulated); pace "
        "it with --rate 1\n",
        kCommand, a.graph.c_str());
    return std::nullopt;
  }
  return spec;
}

/// Feeds the inlets that --topics selects from the recording; false (after saying why) when
/// none is. Notes the channels left out.
bool feed_inlets(const ReplayArgs& a, Executor& ex, record::ReplaySource& source) {
  const record::TopicFilter filter(a.topics);
  std::string left_out;
  for (Inlet* in : ex.inlets()) {
    if (filter.matches(in->topic))
      source.feed(*in);
    else
      left_out += (left_out.empty() ? "" : ", ") + in->topic;
  }
  if (source.fed().empty()) {
    std::fprintf(stderr, "%s: error: --topics '%s' matches none of the channels %s reads\n", kCommand,
                 a.topics.c_str(), a.graph.c_str());
    return false;
  }
  if (!left_out.empty() && !a.quiet)
    std::fprintf(stderr, "note: left out by --topics, not fed (their inputs read nothing): %s\n",
                 left_out.c_str());
  return true;
}

record::Metadata replay_metadata(const ReplayArgs& a, const GraphSpec& spec, const Window& w) {
  record::Metadata meta =
      record::run_metadata(spec.file, spec.source_text, spec.clock.seed, overrides_of(a.sets, 0));
  meta.entries["replay.recording"] = a.file;
  meta.entries["replay.start"] = seconds(w.start_ns);
  meta.entries["replay.end"] = seconds(w.end_ns);
  if (!a.topics.empty()) meta.entries["replay.topics"] = a.topics;
  return meta;
}

void print_fed(const ReplayArgs& a, const record::ReplaySource& source, const RunResult& r) {
  std::uint64_t total = 0;
  for (const auto& f : source.fed()) {
    total += f.injected;
    std::printf("%-32s %10llu messages\n", f.topic.c_str(), static_cast<unsigned long long>(f.injected));
  }
  std::printf(
      "fed %llu messages on %zu channels into %s: %.6f .. %.6f s simulated, %llu ticks in %.3f s wall "
      "(rate %g)%s\n",
      static_cast<unsigned long long>(total), source.fed().size(), a.graph.c_str(), r.start_s, r.sim_s,
      static_cast<unsigned long long>(r.ticks), r.wall_s, a.rate, r.stopped ? " (stopped)" : "");
}

/// cohort replay FILE --graph G.
int replay_graph(const ReplayArgs& a, const Registry& reg) {
  if (a.loop) {
    std::fprintf(
        stderr,
        "%s: error: --loop cannot feed a graph: its state does not rewind with the recording; replay "
        "again instead\n",
        kCommand);
    return kBadInput;
  }
  const StopOnSignal signals;
  record::McapReader reader;
  if (!record::open_or_report(a.file, reader, "replay")) return kBadInput;
  const std::size_t reported = reader.issues().size();
  const auto spec = load_replay_graph(a, reg, reader);
  if (!spec) return kBadInput;
  const std::uint64_t origin = record::time_origin(reader);
  const auto w = window_of(a, reader, origin);
  if (!w) return kBadInput;

  Executor ex(*spec, reg);
  record::ReplaySource source(reader, origin);
  if (!feed_inlets(a, ex, source)) return kBadInput;
  ex.add_source(source);
  std::unique_ptr<record::RunRecording> recording;
  if (!a.record.empty()) {
    int failed = kOk;
    recording =
        start_recording(a.record, a.record_topics, replay_metadata(a, *spec, *w), ex, kCommand, failed);
    if (!recording) return failed;
  }

  ex.start_at(w->start_ns);
  source.start(w->start_ns, w->end_ns);
  RunOptions ro;
  ro.end_ns = w->end_ns;
  ro.rate = a.rate;
  ro.stop = signals.flag();
  RunDisplay display;
  display.command = kCommand;
  display.progress = !a.quiet;
  display.quiet = a.quiet;
  display.total_s = static_cast<double>(w->end_ns) * 1e-9;
  const std::optional<RunResult> r = run_graph(ex, ro, display, recording.get());
  if (!r) return kFailure;
  if (recording && !recording->finish(stderr, a.quiet)) return kFailure;
  print_fed(a, source, *r);
  print_warnings(ex);
  record::report_issues(reader, reported);
  return kOk;
}

/// cohort replay FILE (no graph): releases the messages paced by their log times and counts them.
int replay_messages(const ReplayArgs& a) {
  record::McapReader reader;
  if (!record::open_or_report(a.file, reader, "replay")) return kBadInput;
  const std::size_t reported = reader.issues().size();

  const record::TopicFilter filter(a.topics);
  record::ReadOptions ro;
  for (const auto& [id, ch] : reader.channels())
    if (filter.matches(ch.topic)) ro.channels.push_back(id);
  if (ro.channels.empty()) {
    std::fprintf(stderr, "%s: error: no channel of %s matches --topics '%s'\n", kCommand, a.file.c_str(),
                 a.topics.c_str());
    return kBadInput;
  }
  // Times are relative to the first message of the file (the statistics' start time).
  const std::uint64_t t0 = reader.statistics().message_start_time;
  ro.start = t0 + static_cast<std::uint64_t>(a.start * 1e9 + 0.5);
  if (a.end >= 0) ro.end = t0 + static_cast<std::uint64_t>(a.end * 1e9 + 0.5);

  const StopOnSignal signals;
  std::map<std::uint16_t, ChannelCount> counts;
  double worst_late_s = 0;
  const Pacer pacer(a.rate > 0 ? a.rate : 1.0);
  double offset_s = 0;  // recorded time of earlier loops [s]
  do {
    auto cursor = reader.messages(ro);
    double pass_span_s = 0;
    while (const record::Message* m = cursor.next()) {
      if (signals.flag()->load()) break;
      const double rel_s = double(m->log_time - ro.start) * 1e-9;
      pass_span_s = rel_s;
      if (a.rate > 0) worst_late_s = std::max(worst_late_s, pacer.wait(offset_s + rel_s));
      ChannelCount& c = counts[m->channel_id];
      if (c.count == 0) c.first_ns = m->log_time;
      c.last_ns = m->log_time;
      ++c.count;
    }
    offset_s += pass_span_s;
  } while (a.loop && !signals.flag()->load());
  const double wall_s = pacer.elapsed_s();

  std::uint64_t total = 0;
  for (std::uint16_t id : ro.channels) {
    const ChannelCount& c = counts[id];
    total += c.count;
    std::printf("%-32s %10llu messages  %.6f .. %.6f s\n", reader.channels().at(id).topic.c_str(),
                static_cast<unsigned long long>(c.count), c.count ? double(c.first_ns - t0) * 1e-9 : 0.0,
                c.count ? double(c.last_ns - t0) * 1e-9 : 0.0);
  }
  std::printf("replayed %llu messages on %zu channels in %.3f s wall (rate %g, worst lateness %.3f ms)\n",
              static_cast<unsigned long long>(total), ro.channels.size(), wall_s, a.rate, worst_late_s * 1e3);
  record::report_issues(reader, reported);
  return kOk;
}

int replay(const ReplayArgs& a, const Registry& reg) {
  if (!(a.rate >= 0) || !std::isfinite(a.rate)) {
    std::fprintf(stderr, "%s: error: --rate must be >= 0 (got %g)\n", kCommand, a.rate);
    return kBadInput;
  }
  // Times become nanoseconds in 64 bits: keep them well inside (1e9 s is 31 years).
  constexpr double kMaxSeconds = 1e9;
  for (const auto& [name, v] :
       {std::pair<const char*, double>{"--start", a.start}, {"--end", a.end}, {"--duration", a.duration}})
    if (!(std::fabs(v) <= kMaxSeconds)) {
      std::fprintf(stderr, "%s: error: %s must be between 0 and %g s (got %g)\n", kCommand, name, kMaxSeconds,
                   v);
      return kBadInput;
    }
  if (a.start < 0 || (a.end >= 0 && a.end < a.start)) {
    std::fprintf(stderr, "%s: error: need 0 <= --start <= --end (got %g, %g)\n", kCommand, a.start, a.end);
    return kBadInput;
  }
  if (!a.graph.empty()) return replay_graph(a, reg);
  if (!a.sets.empty() || a.seed >= 0 || a.duration > 0 || !a.record.empty()) {
    std::fprintf(stderr, "%s: error: --set, --seed, --duration and --record need --graph\n", kCommand);
    return kBadInput;
  }
  return replay_messages(a);
}

}  // namespace

void add_replay_command(CLI::App& app, const Registry& reg, int& exit_code) {
  auto a = std::make_shared<ReplayArgs>();
  CLI::App* cmd =
      app.add_subcommand("replay", "Republish a recording's channels paced by their recorded times");
  cmd->add_option("file", a->file, "MCAP recording")->required();
  cmd->add_option("--rate", a->rate, "speed factor (1 = recorded pace, 0 = as fast as possible)");
  cmd->add_option("--start", a->start, "start this far into the recording [s]");
  cmd->add_option("--end", a->end, "end this far into the recording [s]");
  cmd->add_flag("--loop", a->loop, "start over at the end until interrupted");
  cmd->add_option(
      "--topics", a->topics,
      "comma-separated globs of topics to replay (default: all); with --graph: of the channels fed");
  cmd->add_option("--graph", a->graph, "graph to run: FILE provides its `external:` channels");
  cmd->add_option("--set", a->sets, "with --graph: component.param=value (or clock.key=value); repeatable")
      ->allow_extra_args(false);
  cmd->add_option("--seed", a->seed, "with --graph: graph seed (replaces clock.seed)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--duration", a->duration, "with --graph: run this many simulated seconds from the start")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--record", a->record, "with --graph: record the graph's outputs to OUT.mcap");
  cmd->add_option("--record-topics", a->record_topics,
                  "with --record: comma-separated globs of the graph's topics to record (default all)");
  cmd->add_flag("--quiet,-q", a->quiet, "with --graph: print nothing but errors, warnings and the counts");
  cmd->callback([a, &reg, &exit_code] { exit_code = replay(*a, reg); });
}

}  // namespace cohort
