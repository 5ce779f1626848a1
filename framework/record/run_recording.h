// What `cohort run --record FILE [--topics PATTERN]` needs, kept apart from the executor:
// choosing topics, starting the background recorder with the run's metadata, and reporting at
// the end. The CLI connects it to the executor's publish taps:
//
//   RunRecording rec(path, run_metadata(graph, spec.source_text, spec.clock.seed, overrides), wall);
//   const TopicFilter filter(patterns);
//   for (std::size_t i = 0; i < ex.topics().size(); ++i)
//     if (const Topic& t = ex.topics()[i]; filter.matches(t.name)) {
//       const auto id = rec.add(t.name, t.type);
//       ex.on_publish(int(i), [&rec, id](const Topic&, const Slot& s) { rec.push(id, s); });
//     }
//   ... ex.run(...) ...;  rec.finish(stderr, quiet);   // also after SIGINT / SIGTERM
#pragma once

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "framework/core/msg_type.h"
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

class RunRecording {
 public:
  /// Creates the file and writes `run` (see run_metadata()) as its first Metadata record. On a
  /// wall clock, chunks are also written after a second of wall time. Throws RecordError.
  RunRecording(const std::string& path, const Metadata& run, bool wall_clock);
  /// Adds a channel for a topic; returns the id for push().
  std::uint16_t add(const std::string& topic, const MsgType* type) {
    return recorder_->add_channel(topic, type);
  }
  /// Queues the slot's latest sample, logged at its publish time. Never blocks.
  void push(std::uint16_t id, const Slot& s) { recorder_->push(id, s.stamp_ns, s.data); }
  /// Finishes the file and prints what was recorded to `err` ("recorded N messages on K
  /// channels to FILE (M MB)", unless quiet) and any drops as warnings, per channel (always).
  /// Returns false if writing failed (the error is printed).
  bool finish(std::FILE* err, bool quiet);
  const RecordSummary& summary() const { return summary_; }

 private:
  std::string path_;
  std::unique_ptr<Recorder> recorder_;
  RecordSummary summary_;
  bool finished_ = false;
};

}  // namespace cohort::record
