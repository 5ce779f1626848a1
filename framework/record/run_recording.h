// A run's recording as a sink of the executor: `cohort run --record FILE [--topics PATTERN]` and
// `cohort replay --graph G --record FILE`. It starts the background recorder with the run's
// metadata, adds a channel for each topic it is subscribed to, queues every sample (the
// recorder encodes it on the loop thread, so nothing is kept that the slot owns), and reports
// at the end:
//
//   RunRecording rec(path, run_metadata(graph, spec.source_text, spec.clock.seed, overrides), wall);
//   const TopicFilter filter(patterns);
//   ex.subscribe(rec, [&](const Topic& t) { return filter.matches(t.name); });
//   ... ex.run(...) ...;  rec.finish(stderr, quiet);   // also after SIGINT / SIGTERM
#pragma once

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "framework/core/io.h"
#include "framework/record/recorder.h"

namespace cohort::record {

/// Comma-separated glob patterns over topic names ("plant.*,vision_?.observation"); an empty
/// filter matches every topic.
class TopicFilter {
 public:
  explicit TopicFilter(const std::string& patterns = "");
  bool matches(const std::string& topic) const;
  const std::vector<std::string>& patterns() const { return patterns_; }

 private:
  std::vector<std::string> patterns_;
};

class RunRecording final : public Sink {
 public:
  /// Creates the file and writes `run` (see run_metadata()) as its first Metadata record. On a
  /// wall clock, chunks are also written after a second of wall time. Throws RecordError.
  RunRecording(const std::string& path, const Metadata& run, bool wall_clock);
  /// Adds a channel for the topic (channels are numbered in subscription order).
  void on_subscribe(const Topic& topic) override;
  /// Queues the sample, logged at its publish time. Never blocks.
  void on_sample(const Topic& topic, const Slot& s) override {
    recorder_->push(channel_[static_cast<std::size_t>(topic.index)], s.stamp_ns, s.data);
  }
  /// Adds the samples dropped so far (a full queue) to by_topic[Topic::index], for the topics
  /// recorded. Thread-safe.
  void add_dropped(std::vector<std::uint64_t>& by_topic) const;
  /// Finishes the file and prints what was recorded to `err` ("recorded N messages on K
  /// channels to FILE (M MB)", unless quiet) and any drops as warnings, per channel (always).
  /// Returns false if writing failed (the error is printed).
  bool finish(std::FILE* err, bool quiet);
  const RecordSummary& summary() const { return summary_; }

 private:
  std::string path_;
  std::unique_ptr<Recorder> recorder_;
  std::vector<std::uint16_t> channel_;  // by Topic::index
  RecordSummary summary_;
  bool finished_ = false;
};

}  // namespace cohort::record
