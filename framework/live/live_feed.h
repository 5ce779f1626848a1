// The live server's sink: on the loop thread it counts every sample of every topic (TopicCounts,
// for the live graph) and encodes each sample of a topic some client subscribed to (the same
// CDR bytes, encapsulation header included, that the recorder writes) into a batch under a short
// mutex; the server thread takes the batch whole every few milliseconds. The loop makes no
// system call for it (waking the server per sample cost a Sim 1 run a third of its speed).
// Topics no client subscribed to cost the count and one relaxed atomic load per publish.
//
// A dry replay has no graph: its recorded channels are added with add_channel() and their
// recorded bytes handed over with push().
//
// The batch is bounded: when the server thread falls behind by more than max_batch_bytes, a
// topic's further samples replace each other in a one-sample slot per topic (the latest is what
// a live view needs) until the server takes them; those replaced are counted as dropped.
//
// A seek (begin_seek .. end_seek) hands nothing over while the loop runs ahead; at its end the
// latest sample of every subscribed topic goes out, so a client sees the state at the time
// sought at once.
#pragma once

#include <atomic>
#include <cstdint>
#include <deque>
#include <mutex>
#include <string>
#include <vector>

#include "framework/core/io.h"
#include "framework/live/topic_counts.h"

namespace cohort::live {

/// A topic as the feed knows it (by topic index), and as it is advertised.
struct FeedTopic {
  std::string name;  ///< "component.port"; empty: not subscribed
  std::string schema_name;
  std::string schema;
  std::string encoding = "cdr";
  std::string schema_encoding = "omgidl";
  const MsgType* type = nullptr;  ///< a graph's topic: encodes its samples; null for recorded bytes
  const Slot* slot = nullptr;     ///< a graph's topic: its latest sample
};

/// One handed-off sample: its bytes are bytes[offset, offset + size).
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
  /// Loop thread: counts the sample, and encodes and hands it off when a client wants the topic.
  /// Never blocks on the network.
  void on_sample(const Topic& topic, const Slot& sample) override;
  /// Loop thread: the run starts over; the counts do too.
  void on_rewind() override;

  /// Before the run: a recorded channel whose messages push() hands over; returns its index.
  int add_channel(FeedTopic topic);
  /// Loop thread: one recorded message of channel `topic` (its bytes as recorded; the latest of
  /// each channel is kept for the end of a seek).
  void push(int topic, std::int64_t stamp_ns, const std::uint8_t* data, std::size_t size);

  /// Loop thread: a seek starts; samples are counted but not handed off.
  void begin_seek() { seeking_ = true; }
  /// Loop thread: the seek is done; hands off the latest sample of every subscribed topic.
  void end_seek();

  /// Before the run: simulated time the counts start from [ns] (the run's first tick).
  void set_start(std::int64_t start_ns);
  /// Loop thread: the counts at now_ns [ns], by topic index.
  void summarize(std::int64_t now_ns, std::vector<TopicCounts::Summary>& out) const {
    counts_.summarize(now_ns, out);
  }

  /// Every topic slot, by topic index (names empty where not subscribed).
  const std::vector<FeedTopic>& topics() const { return topics_; }
  /// Server thread: `delta` more (or fewer) clients want `topic`.
  void want(int topic, int delta);
  /// Server thread: swaps the pending samples into `out` (cleared first), the latest per topic
  /// kept through an overflow appended last.
  void take(FeedBatch& out);
  /// Samples replaced in an overflow slot before the server took them.
  std::uint64_t dropped() const { return dropped_.load(std::memory_order_relaxed); }

 private:
  struct Held {  // one sample kept aside: an overflow, or a recorded channel's latest message
    bool held = false;
    std::int64_t stamp_ns = 0;
    std::vector<std::uint8_t> bytes;
  };
  std::size_t slot_of(std::size_t k);  // grows the per-topic vectors to hold topic k
  bool wanted(std::size_t k) const { return wanted_[k].load(std::memory_order_relaxed) > 0; }
  template <class Fill>
  void hand_off(std::size_t k, std::int64_t stamp_ns, Fill&& fill);

  std::size_t max_batch_bytes_;
  std::vector<FeedTopic> topics_;
  std::deque<std::atomic<int>> wanted_;  // clients subscribed, by topic index
  TopicCounts counts_;                   // loop thread
  std::int64_t start_ns_ = 0;
  bool seeking_ = false;      // loop thread
  std::vector<Held> latest_;  // loop thread: each recorded channel's latest message
  std::mutex mutex_;
  FeedBatch batch_;                 // guarded by mutex_
  std::vector<Held> overflow_;      // guarded by mutex_, by topic index
  std::vector<int> overflow_held_;  // guarded by mutex_: topics with a held sample
  std::atomic<std::uint64_t> dropped_{0};
};

}  // namespace cohort::live
