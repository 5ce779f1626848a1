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
// recording, or --end, or --duration seconds after the start. Before each tick a ReplaySource
// (framework/record/replay_source.h) decodes every message logged up to the tick into the slot
// of its channel, which the channel's consumers are connected to: an input reads the latest
// recorded sample at or before the tick, as live; a recorded producer steps like a component
// with direct feedthrough, so a consumer without feedthrough reads the sample before the tick
// (what it read in the recorded run when the producer had feedthrough or came after it). --rate R paces
// simulated time to wall time at R (1 = the recorded pace, 0 = as fast as possible); the outputs do not
// depend on it.
// --topics restricts the channels fed: a listed channel left out feeds nothing, and its inputs
// read "nothing published", as if its producer had fallen silent. --loop is refused with a
// graph: a graph's state does not rewind with the recording. --record OUT records the graph's
// own outputs as cohort run --record does (deterministic: the same recording, graph and seed
// give the same file, byte for byte).
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <map>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "framework/cli/commands.h"
#include "framework/cli/load.h"
#include "framework/cli/progress.h"
#include "framework/cli/run_support.h"
#include "framework/exec/executor.h"
#include "framework/record/mcap_reader.h"
#include "framework/record/replay_source.h"
#include "framework/record/run_metadata.h"
#include "framework/record/run_recording.h"

namespace cohort {
namespace {

std::atomic<bool> g_replay_stop{false};
extern "C" void on_replay_signal(int) {
  g_replay_stop.store(true);
}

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

struct ChannelCount {
  std::uint64_t count = 0;
  std::uint64_t first_ns = 0, last_ns = 0;  // recorded log times [ns]
};

std::string seconds(std::int64_t ns) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6f", static_cast<double>(ns) * 1e-9);
  return b;
}

// Opens the recording, printing why it cannot be read, or what its recovery scan kept.
bool open_recording(const std::string& file, record::McapReader& reader) {
  if (!reader.open(file)) {
    std::fprintf(stderr, "cohort replay: error: %s\n", reader.error().c_str());
    return false;
  }
  if (!reader.issues().empty()) std::fputs(reader.issues_text().c_str(), stderr);
  return true;
}

/// cohort replay FILE --graph G.
int replay_graph(const ReplayArgs& a, const Registry& reg) {
  if (a.loop) {
    std::fprintf(
        stderr,
        "cohort replay: error: --loop cannot feed a graph: its state does not rewind with the recording; "
        "replay again instead\n");
    return kBadInput;
  }
  record::McapReader reader;
  if (!open_recording(a.file, reader)) return kBadInput;
  LoadOptions opts;
  opts.overrides = a.sets;
  if (a.seed >= 0) opts.seed = static_cast<std::uint64_t>(a.seed);
  opts.recording = channels_of(reader, a.file);
  auto spec = load_or_report(a.graph, reg, opts);
  if (!spec) return kBadInput;
  if (spec->recorded.empty()) {
    std::fprintf(
        stderr,
        "cohort replay: error: %s lists no channels under 'recorded:', so the recording feeds nothing; "
        "run it with cohort run\n",
        a.graph.c_str());
    return kBadInput;
  }
  if (spec->clock.mode != ClockMode::Simulated) {
    std::fprintf(
        stderr,
        "cohort replay: error: %s: a replay runs the graph on its simulated clock (clock.mode: simulated); "
        "pace it with --rate 1\n",
        a.graph.c_str());
    return kBadInput;
  }

  // The time window, in graph time [ns] (log time minus the origin).
  const std::uint64_t origin = record::time_origin(reader);
  const std::int64_t start_ns = std::llround(a.start * 1e9);
  const std::uint64_t last = reader.statistics().message_end_time;
  std::int64_t end_ns = last >= origin ? static_cast<std::int64_t>(last - origin) : 0;
  if (a.end >= 0) end_ns = std::llround(a.end * 1e9);
  if (a.duration > 0) end_ns = std::min<std::int64_t>(end_ns, start_ns + std::llround(a.duration * 1e9));
  if (start_ns > end_ns) {
    std::fprintf(stderr, "cohort replay: error: --start %g s is after the end of %s (%s s)\n", a.start,
                 a.file.c_str(), seconds(end_ns).c_str());
    return kBadInput;
  }

  Executor ex(*spec, reg);
  record::ReplaySource source(reader, origin);
  const record::TopicFilter filter(a.topics);
  std::vector<std::string> left_out;
  for (const RecordedSpec& r : spec->recorded)
    if (filter.matches(r.topic))
      source.feed(r.topic, r.type);
    else
      left_out.push_back(r.topic);
  if (source.fed().empty()) {
    std::fprintf(stderr, "cohort replay: error: --topics '%s' matches none of the channels %s reads\n",
                 a.topics.c_str(), a.graph.c_str());
    return kBadInput;
  }
  for (const ConnectionSpec& c : spec->recorded_connections) {
    const std::string topic = c.from_component + "." + c.from_port;
    const int to = ex.find(c.to_component);
    const ComponentSchema& schema = ex.schema(static_cast<std::size_t>(to));
    // The slots fed above (none if left out); a consumer without direct feedthrough steps before
    // the recorded producer within a tick, as it would before a live one with feedthrough.
    const Slot* slot = source.feed(topic, nullptr, !schema.feedthrough);
    if (!slot) continue;
    const auto& ins = schema.inputs;
    for (std::size_t i = 0; i < ins.size(); ++i)
      if (ins[i].name == c.to_port)
        ex.context(static_cast<std::size_t>(to)).connect_input(static_cast<int>(i), slot);
  }
  if (!left_out.empty() && !a.quiet) {
    std::string s;
    for (const auto& t : left_out) s += (s.empty() ? "" : ", ") + t;
    std::fprintf(stderr, "note: left out by --topics, not fed (their inputs read nothing): %s\n", s.c_str());
  }

  std::unique_ptr<record::RunRecording> recording;
  if (!a.record.empty()) {
    try {
      record::Metadata meta =
          record::run_metadata(spec->file, spec->source_text, spec->clock.seed, overrides_of(a.sets, 0));
      meta.entries["replay.recording"] = a.file;
      meta.entries["replay.start"] = seconds(start_ns);
      meta.entries["replay.end"] = seconds(end_ns);
      if (!a.topics.empty()) meta.entries["replay.topics"] = a.topics;
      recording = record_topics(a.record, a.record_topics, meta, ex);
    } catch (const std::invalid_argument& e) {
      std::fprintf(stderr, "cohort replay: error: %s\n", e.what());
      return kBadInput;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "cohort replay: error: cannot record to '%s': %s\n", a.record.c_str(), e.what());
      return kFailure;
    }
  }

  g_replay_stop.store(false);
  std::signal(SIGINT, on_replay_signal);
  std::signal(SIGTERM, on_replay_signal);
  ex.start_at(start_ns);
  source.start(start_ns, end_ns);
  const std::int64_t first_ns = ex.now_ns();
  Progress progress(static_cast<double>(end_ns) * 1e-9, isatty(STDERR_FILENO) != 0);
  const auto wall0 = std::chrono::steady_clock::now();
  auto next_progress = wall0;
  std::uint64_t ticks = 0;
  bool stopped = false;
  auto wall_s = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  };
  try {
    while (ex.now_ns() <= end_ns) {
      if (g_replay_stop.load()) {
        stopped = true;
        break;
      }
      const std::int64_t now = ex.now_ns();
      if (a.rate > 0)
        std::this_thread::sleep_until(
            wall0 + std::chrono::duration<double>(static_cast<double>(now - first_ns) * 1e-9 / a.rate));
      source.advance_to(now);
      ex.tick();
      ++ticks;
      if (!a.quiet && (a.rate > 0 || (ticks & 63) == 0)) {
        const auto t = std::chrono::steady_clock::now();
        if (t >= next_progress) {
          progress.update(static_cast<double>(now) * 1e-9, wall_s());
          next_progress = t + std::chrono::milliseconds(100);
        }
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cohort replay: error: %s\n", e.what());
    if (recording) recording->finish(stderr, a.quiet);
    return kFailure;
  }
  const double wall = wall_s();
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  const std::int64_t reached = ticks ? ex.now_ns() - ex.step_ns() : first_ns;
  if (!a.quiet) progress.finish(static_cast<double>(reached) * 1e-9, wall);
  if (recording && !recording->finish(stderr, a.quiet)) return kFailure;

  std::uint64_t total = 0;
  for (const auto& f : source.fed()) {
    total += f.injected;
    std::printf("%-32s %10llu messages\n", f.topic.c_str(), static_cast<unsigned long long>(f.injected));
  }
  std::printf(
      "fed %llu messages on %zu channels into %s: %s .. %s s simulated, %llu ticks in %.3f s wall "
      "(rate %g)%s\n",
      static_cast<unsigned long long>(total), source.fed().size(), a.graph.c_str(), seconds(first_ns).c_str(),
      seconds(reached).c_str(), static_cast<unsigned long long>(ticks), wall, a.rate,
      stopped ? " (stopped)" : "");
  print_warnings(ex);
  if (!reader.issues().empty()) std::fputs(reader.issues_text().c_str(), stderr);
  return kOk;
}

int replay(const ReplayArgs& a, const Registry& reg) {
  if (!(a.rate >= 0) || !std::isfinite(a.rate)) {
    std::fprintf(stderr, "cohort replay: error: --rate must be >= 0 (got %g)\n", a.rate);
    return kBadInput;
  }
  // Times become nanoseconds in 64 bits: keep them well inside (1e9 s is 31 years).
  constexpr double kMaxSeconds = 1e9;
  for (const auto& [name, v] :
       {std::pair<const char*, double>{"--start", a.start}, {"--end", a.end}, {"--duration", a.duration}})
    if (!(std::fabs(v) <= kMaxSeconds)) {
      std::fprintf(stderr, "cohort replay: error: %s must be between 0 and %g s (got %g)\n", name,
                   kMaxSeconds, v);
      return kBadInput;
    }
  if (a.start < 0 || (a.end >= 0 && a.end < a.start)) {
    std::fprintf(stderr, "cohort replay: error: need 0 <= --start <= --end (got %g, %g)\n", a.start, a.end);
    return kBadInput;
  }
  if (!a.graph.empty()) return replay_graph(a, reg);
  if (!a.sets.empty() || a.seed >= 0 || a.duration > 0 || !a.record.empty()) {
    std::fprintf(stderr, "cohort replay: error: --set, --seed, --duration and --record need --graph\n");
    return kBadInput;
  }
  record::McapReader reader;
  if (!open_recording(a.file, reader)) return kBadInput;

  const record::TopicFilter filter(a.topics);
  record::ReadOptions ro;
  for (const auto& [id, ch] : reader.channels())
    if (filter.matches(ch.topic)) ro.channels.push_back(id);
  if (ro.channels.empty()) {
    std::fprintf(stderr, "cohort replay: error: no channel of %s matches --topics '%s'\n", a.file.c_str(),
                 a.topics.c_str());
    return kBadInput;
  }
  // Times are relative to the first message of the file (the statistics' start time).
  const std::uint64_t t0 = reader.statistics().message_start_time;
  ro.start = t0 + static_cast<std::uint64_t>(a.start * 1e9 + 0.5);
  if (a.end >= 0) ro.end = t0 + static_cast<std::uint64_t>(a.end * 1e9 + 0.5);

  g_replay_stop.store(false);
  std::signal(SIGINT, on_replay_signal);
  std::signal(SIGTERM, on_replay_signal);

  std::map<std::uint16_t, ChannelCount> counts;
  double worst_late_s = 0;
  const auto wall0 = std::chrono::steady_clock::now();
  double wall_offset_s = 0;  // replayed time of earlier loops [s]
  do {
    auto cursor = reader.messages(ro);
    double pass_span_s = 0;
    while (const record::Message* m = cursor.next()) {
      if (g_replay_stop.load()) break;
      const double rel_s = double(m->log_time - ro.start) * 1e-9;
      pass_span_s = rel_s;
      if (a.rate > 0) {
        const double due_s = wall_offset_s + rel_s / a.rate;
        const auto due = wall0 + std::chrono::duration<double>(due_s);
        std::this_thread::sleep_until(due);
        const double late = std::chrono::duration<double>(std::chrono::steady_clock::now() - due).count();
        worst_late_s = std::max(worst_late_s, late);
      }
      ChannelCount& c = counts[m->channel_id];
      if (c.count == 0) c.first_ns = m->log_time;
      c.last_ns = m->log_time;
      ++c.count;
    }
    if (a.rate > 0) wall_offset_s += pass_span_s / a.rate;
  } while (a.loop && !g_replay_stop.load());
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);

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
  if (!reader.issues().empty()) std::fputs(reader.issues_text().c_str(), stderr);
  return kOk;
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
  cmd->add_option("--graph", a->graph, "graph to feed: its `recorded:` channels come from FILE");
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
