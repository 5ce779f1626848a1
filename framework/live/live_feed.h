// The live server's sink: on the loop thread it encodes each sample of a topic some client
// subscribed to (the same CDR bytes, encapsulation header included, that the recorder writes)
// into a batch under a short mutex; the server thread takes the batch whole every few
// milliseconds. The loop makes no system call for it (waking the server per sample cost a
// Sim 1 run a third of its speed). Topics no client subscribed to cost one relaxed atomic load
// per publish.
//
// The batch is bounded: when the server thread falls behind by more than max_batch_bytes, a
// topic's further samples replace each other in a one-sample slot per topic (the latest is what
// a live view needs) until the server takes them; those replaced are counted as dropped.
#pragma once

#include <atomic>
#include <cstdint>
#include <deque>
#include <mutex>
#include <string>
#include <vector>

#include "framework/core/io.h"

namespace cohort::live {

/// A topic as the feed knows it (by Topic::index).
struct FeedTopic {
  std::string name;  ///< "component.port"; empty: not subscribed
  const MsgType* type = nullptr;
  int component = 0;  ///< producing instance index
};

/// One handed-off sample: its CDR bytes are bytes[offset, offset + size).
struct FeedSample {
  int topic = 0;
  std::int64_t stamp_ns = 0;
  std::size_t offset = 0;
  std::size_t size = 0;
};

/// What the server thread takes.
struct FeedBatch {
  std::vector<FeedSample> samples;  ///< in publish order
  std::vector<std::uint8_t> bytes;
  void clear() {
    samples.clear();
    bytes.clear();
  }
};

class LiveFeed final : public Sink {
 public:
  explicit LiveFeed(std::size_t max_batch_bytes = 8u << 20);

  /// Before the run: records the topic (the executor calls it once per subscribed topic).
  void on_subscribe(const Topic& topic) override;
  /// Loop thread: encodes and hands off the sample when a client wants the topic. Never blocks
  /// on the network.
  void on_sample(const Topic& topic, const Slot& sample) override;

  /// Every topic slot, by Topic::index (names empty where not subscribed).
  const std::vector<FeedTopic>& topics() const { return topics_; }
  /// Server thread: `delta` more (or fewer) clients want `topic`.
  void want(int topic, int delta);
  /// Server thread: swaps the pending samples into `out` (cleared first), the latest per topic
  /// kept through an overflow appended last.
  void take(FeedBatch& out);
  /// Samples replaced in an overflow slot before the server took them.
  std::uint64_t dropped() const { return dropped_.load(std::memory_order_relaxed); }

 private:
  struct Overflow {
    bool held = false;
    std::int64_t stamp_ns = 0;
    std::vector<std::uint8_t> bytes;
  };
  std::size_t max_batch_bytes_;
  std::vector<FeedTopic> topics_;
  std::deque<std::atomic<int>> wanted_;  // clients subscribed, by topic index
  std::mutex mutex_;
  FeedBatch batch_;                 // guarded by mutex_
  std::vector<Overflow> overflow_;  // guarded by mutex_, by topic index
  std::vector<int> overflow_held_;  // guarded by mutex_: topics with a held sample
  std::atomic<std::uint64_t> dropped_{0};
};

}  // namespace cohort::live
