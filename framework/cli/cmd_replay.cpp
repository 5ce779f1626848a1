// cohort replay FILE: republishes a recording's channels paced by their recorded log times.
//
// Design: the recording is read through the reader's time window (--start/--end, seeking by the
// chunk index) and the channel filter (--topics globs over topic names). Each message is released
// when wall time since the start reaches (log_time - first log_time) / rate; --rate 0 releases
// them as fast as they can be read (useful in tests and to check counts). --loop starts over at
// the end until interrupted. At the end it prints, per channel, the count and the recorded and
// replayed time spans, and the worst lateness of a release against its due time, so pacing can
// be checked. Without --graph the replay goes into nothing (a dry replay); feeding a graph
// (--graph) is not available yet and is refused with a clear error rather than ignored.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <map>
#include <string>
#include <thread>

#include "framework/cli/commands.h"
#include "framework/record/mcap_reader.h"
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
};

struct ChannelCount {
  std::uint64_t count = 0;
  std::uint64_t first_ns = 0, last_ns = 0;  // recorded log times [ns]
};

int replay(const ReplayArgs& a) {
  if (!a.graph.empty()) {
    std::fprintf(stderr,
                 "cohort replay: error: --graph is not available yet; replay without it is a dry replay\n");
    return kBadInput;
  }
  if (a.rate < 0) {
    std::fprintf(stderr, "cohort replay: error: --rate must be >= 0 (got %g)\n", a.rate);
    return kBadInput;
  }
  if (a.start < 0 || (a.end >= 0 && a.end < a.start)) {
    std::fprintf(stderr, "cohort replay: error: need 0 <= --start <= --end (got %g, %g)\n", a.start, a.end);
    return kBadInput;
  }
  record::McapReader reader;
  if (!reader.open(a.file)) {
    std::fprintf(stderr, "cohort replay: error: %s\n", reader.error().c_str());
    return kBadInput;
  }
  if (!reader.issues().empty()) std::fputs(reader.issues_text().c_str(), stderr);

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
  (void)reg;
  auto a = std::make_shared<ReplayArgs>();
  CLI::App* cmd =
      app.add_subcommand("replay", "Republish a recording's channels paced by their recorded times");
  cmd->add_option("file", a->file, "MCAP recording")->required();
  cmd->add_option("--rate", a->rate, "speed factor (1 = recorded pace, 0 = as fast as possible)");
  cmd->add_option("--start", a->start, "start this far into the recording [s]");
  cmd->add_option("--end", a->end, "end this far into the recording [s]");
  cmd->add_flag("--loop", a->loop, "start over at the end until interrupted");
  cmd->add_option("--topics", a->topics, "comma-separated globs of topics to replay (default: all)");
  cmd->add_option("--graph", a->graph, "graph to feed (not available yet)");
  cmd->callback([a, &exit_code] { exit_code = replay(*a); });
}

}  // namespace cohort
