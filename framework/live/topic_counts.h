// Per-topic counts for the live graph, kept on the loop thread: samples published, the stamp of
// the latest, and publishes per 100 ms of simulated time in a ring of buckets, so a rate over the
// last second of simulated time is exact and counting costs a few plain stores per publish.
// Read only on the loop thread too (summarize), which hands the result to the server thread.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <vector>

namespace cohort::live {

class TopicCounts {
 public:
  /// Width of a bucket [ns] and the number of buckets a rate is taken over (one second).
  static constexpr std::int64_t kBucketNs = 100000000;
  static constexpr int kWindowBuckets = 10;

  /// Topic slots (by topic index); new ones start at nothing counted.
  void resize(std::size_t topics) { t_.resize(topics); }
  /// Counts start over, from simulated time from_ns [ns] (a run's first tick; a rewind).
  void reset(std::int64_t from_ns);

  /// One sample of `topic` stamped stamp_ns [ns].
  void count(std::size_t topic, std::int64_t stamp_ns) {
    Topic& t = t_[topic];
    ++t.count;
    t.last_ns = stamp_ns;
    const std::int64_t b = bucket_of(stamp_ns);
    const std::size_t k = static_cast<std::size_t>(b) & (kRing - 1);
    if (t.id[k] != b) {
      t.id[k] = b;
      t.n[k] = 0;
    }
    ++t.n[k];
  }
  /// One sample of `topic` dropped before a client got it.
  void drop(std::size_t topic) { ++t_[topic].dropped; }

  struct Summary {
    std::uint64_t count = 0;         ///< samples published
    std::int64_t last_ns = -1;       ///< stamp of the latest [ns], -1 when none
    std::uint64_t window_count = 0;  ///< publishes over the window
    std::int64_t window_ns = 0;      ///< the window: whole buckets before now's, at most a second [ns]
    std::uint64_t dropped = 0;       ///< counted by drop()
    double rate_hz() const {         ///< publishes per simulated second over the window
      return window_ns > 0 ? static_cast<double>(window_count) * 1e9 / static_cast<double>(window_ns) : 0.0;
    }
  };
  /// Every topic at simulated time now_ns [ns] (the latest tick run).
  void summarize(std::int64_t now_ns, std::vector<Summary>& out) const;

 private:
  static constexpr std::size_t kRing = 16;  // > kWindowBuckets + 1, a power of two
  static std::int64_t bucket_of(std::int64_t ns) { return ns >= 0 ? ns / kBucketNs : -1; }
  struct Topic {
    std::uint64_t count = 0;
    std::int64_t last_ns = -1;
    std::uint64_t dropped = 0;
    std::array<std::int64_t, kRing> id;  // the bucket each ring slot counts
    std::array<std::uint32_t, kRing> n{};
    Topic() { id.fill(std::numeric_limits<std::int64_t>::min()); }
  };
  std::vector<Topic> t_;
  std::int64_t first_bucket_ = 0;  // the first whole bucket counted since reset()
};

}  // namespace cohort::live
