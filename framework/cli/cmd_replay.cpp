// cohort replay FILE: republishes a recording's channels paced by their recorded log times,
// into nothing (a dry replay) or into a graph (--graph G).
//
// Dry replay: the recording is read through the reader's time window (--start/--end, seeking by
// the chunk index) and the channel filter (--topics globs over topic names), by ReplayPlayer
// (replay_player.h). Each message is released when wall time since the start reaches
// (log_time - window start) / rate; --rate 0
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
//
// --live [ADDR:]PORT serves the replay as cohort run --live serves a run (framework/cli/live_run.h),
// paced at --rate (1 unless given), with one more service, seek ({"time_ns": N}): a dry replay
// serves the recorded channels with their recorded schemas and bytes, and the recording's graph
// when it holds a cohort run's; with --graph, G's outputs and the channels fed, and a seek back
// runs G again from the start (refused with --record, whose file would hold that stretch twice).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "framework/cli/commands.h"
#include "framework/cli/live_run.h"
#include "framework/cli/load.h"
#include "framework/cli/plugins.h"
#include "framework/cli/replay_player.h"
#include "framework/cli/run_support.h"
#include "framework/exec/executor.h"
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
  LiveArgs live;  ///< --live
};

constexpr const char* kCommand = "cohort replay";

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
  // A log time past the int64 range (any u64 is valid MCAP) ends the window at the range's end.
  const std::uint64_t span = last >= origin ? last - origin : 0;
  w.end_ns =
      static_cast<std::int64_t>(std::min<std::uint64_t>(span, std::numeric_limits<std::int64_t>::max()));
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
  add_plugin_metadata(meta.entries);
  meta.entries["replay.recording"] = a.file;
  meta.entries["replay.start"] = seconds(w.start_ns);
  meta.entries["replay.end"] = seconds(w.end_ns);
  if (!a.topics.empty()) meta.entries["replay.topics"] = a.topics;
  return meta;
}

/// The live session of a replay with a graph: the graph as cohort run --live serves it, the fed
/// channels too, seeks within the window.
std::unique_ptr<live::LiveSession> start_live_graph(const ReplayArgs& a, Executor& ex, const Registry& reg,
                                                    const record::ReplaySource& source, const Window& w,
                                                    record::RunRecording* recording, RunOptions& ro,
                                                    int& code) {
  LiveGraphExtras x;
  x.seek_range = std::make_pair(w.start_ns, w.end_ns);
  if (recording) {
    x.no_seek_back =
        "a seek back is refused while recording (--record): the file would hold that stretch twice";
    x.drops.push_back(
        [recording](std::vector<std::uint64_t>& by_topic) { recording->add_dropped(by_topic); });
  }
  for (Inlet* in : ex.inlets()) {
    bool fed = false;
    for (const auto& f : source.fed()) fed = fed || f.topic == in->topic;
    if (!fed) x.unfed.push_back(in->topic);
  }
  x.metadata = {{"recording", a.file}};
  return start_live(a.live, ex, reg, ro, std::move(x), a.quiet, code);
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
  std::unique_ptr<live::LiveSession> live;
  int live_failed = kOk;
  if (a.live.on() && !(live = start_live_graph(a, ex, reg, source, *w, recording.get(), ro, live_failed)))
    return live_failed;
  RunDisplay display;
  display.command = kCommand;
  display.progress = !a.quiet;
  display.quiet = a.quiet;
  display.total_s = static_cast<double>(w->end_ns) * 1e-9;
  const std::optional<RunResult> r = run_graph(ex, ro, display, recording.get());
  if (live) live->finish();
  if (!r) return kFailure;
  if (recording && !recording->finish(stderr, a.quiet)) return kFailure;
  print_fed(a, source, *r);
  print_warnings(ex);
  record::report_issues(reader, reported);
  return kOk;
}

/// The messages a dry replay plays: the channels --topics selects, from --start to --end (from
/// the recording's first message); false (after saying why) when no channel matches.
bool dry_window(const ReplayArgs& a, const record::McapReader& reader, record::ReadOptions& ro) {
  const record::TopicFilter filter(a.topics);
  for (const auto& [id, ch] : reader.channels())
    if (filter.matches(ch.topic)) ro.channels.push_back(id);
  if (ro.channels.empty()) {
    std::fprintf(stderr, "%s: error: no channel of %s matches --topics '%s'\n", kCommand, a.file.c_str(),
                 a.topics.c_str());
    return false;
  }
  const std::uint64_t t0 = reader.statistics().message_start_time;
  ro.start = t0 + static_cast<std::uint64_t>(a.start * 1e9 + 0.5);
  if (a.end >= 0) ro.end = t0 + static_cast<std::uint64_t>(a.end * 1e9 + 0.5);
  return true;
}

/// The live session of a dry replay, and each played channel's index in its feed (by channel id).
std::unique_ptr<live::LiveSession> start_live_dry(const ReplayArgs& a, record::McapReader& reader,
                                                  const record::ReadOptions& ro, const Registry& reg,
                                                  const std::atomic<bool>* stop, std::vector<int>& index,
                                                  int& code) {
  LiveRecording rec;
  rec.reader = &reader;
  rec.file = a.file;
  rec.channels = ro.channels;
  rec.origin_ns = record::time_origin(reader);
  const std::uint64_t from = std::max(ro.start, rec.origin_ns);
  const std::uint64_t to = std::max(std::min(ro.end, reader.statistics().message_end_time), from);
  rec.range = {static_cast<std::int64_t>(from - rec.origin_ns),
               static_cast<std::int64_t>(to - rec.origin_ns)};
  rec.rate = a.rate;
  rec.stop = stop;
  return start_live_replay(a.live, rec, reg, index, a.quiet, code);
}

void print_played(const ReplayArgs& a, const record::McapReader& reader, const record::ReadOptions& ro,
                  const PlayResult& r) {
  const std::uint64_t t0 = reader.statistics().message_start_time;
  std::uint64_t total = 0;
  for (std::uint16_t id : ro.channels) {
    const auto it = r.channels.find(id);
    const PlayedChannel c = it != r.channels.end() ? it->second : PlayedChannel{};
    total += c.count;
    std::printf("%-32s %10llu messages  %.6f .. %.6f s\n", reader.channels().at(id).topic.c_str(),
                static_cast<unsigned long long>(c.count), c.count ? double(c.first_ns - t0) * 1e-9 : 0.0,
                c.count ? double(c.last_ns - t0) * 1e-9 : 0.0);
  }
  std::printf("replayed %llu messages on %zu channels in %.3f s wall (rate %g, worst lateness %.3f ms)\n",
              static_cast<unsigned long long>(total), ro.channels.size(), r.wall_s, a.rate,
              r.worst_late_s * 1e3);
}

/// cohort replay FILE (no graph): releases the messages paced by their log times and counts them;
/// with --live, into the live session.
int replay_messages(const ReplayArgs& a, const Registry& reg) {
  record::McapReader reader;
  if (!record::open_or_report(a.file, reader, "replay")) return kBadInput;
  const std::size_t reported = reader.issues().size();
  record::ReadOptions ro;
  if (!dry_window(a, reader, ro)) return kBadInput;

  const StopOnSignal signals;
  PlayOptions po;
  po.rate = a.rate;
  po.loop = a.loop;
  po.stop = signals.flag();
  ReplayPlayer player(reader, ro, record::time_origin(reader));
  std::unique_ptr<live::LiveSession> live;
  std::vector<int> index;
  int live_failed = kOk;
  if (a.live.on()) {
    if (!(live = start_live_dry(a, reader, ro, reg, signals.flag(), index, live_failed))) return live_failed;
    live::LiveSession* s = live.get();
    po.gate = [s, &player](double& rate) { return s->gate(player.next_ns(), rate); };
    po.on_message = [s, &index](const record::Message& m, std::int64_t t_ns) {
      s->feed().push(index[m.channel_id], t_ns, m.data, m.size);
    };
    po.on_rewind = [s] { s->feed().on_rewind(); };
  }
  const PlayResult r = player.run(po);
  if (live) live->finish();
  print_played(a, reader, ro, r);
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
  return replay_messages(a, reg);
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
  add_live_options(cmd, a->live);
  cmd->callback([a, &reg, &exit_code] { exit_code = replay(*a, reg); });
}

}  // namespace cohort
