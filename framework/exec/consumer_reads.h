// When the consumers in other processes read a topic of a split graph (framework/exec/partition.h):
// which of its producer's steps someone reads, so that a transport of the lockstep rule
// (framework/exec/lockstep.h) can leave out the samples and reports nobody reads. A consumer
// reads the latest sample of its producer's last step at or before its own tick (when the
// producer comes before it in the whole graph's tick order) or before it (when it comes after);
// a sample superseded before any consumer's read is never read.
#pragma once

#include <cstdint>
#include <vector>

#include "framework/core/graph_spec.h"
#include "framework/core/registry.h"
#include "framework/exec/partition.h"

namespace cohort {

/// The reads of one topic by the components of other processes.
struct TopicReads {
  struct Read {
    std::uint64_t period_ticks = 1;  ///< the consumer steps on ticks 0, period, 2 period, ...
    bool this_tick = true;           ///< its read at tick k sees a sample of tick k
  };
  std::vector<Read> reads;
  std::uint64_t producer_period_ticks = 1;

  /// Does some consumer read the producer's step at tick s as its latest, when the producer's
  /// next step that may publish comes at tick `next` (> s)? Then a sample of s, or word that the
  /// step published none, is needed; otherwise nobody reads it.
  bool needed(std::uint64_t s, std::uint64_t next) const;
};

/// The reads of each topic in `topics` (from cross_topics(whole)), in that order. `whole` must have
/// passed validation, with every component's process set as partition() takes it.
std::vector<TopicReads> consumer_reads(const GraphSpec& whole, const Registry& registry,
                                       const std::vector<CrossTopic>& topics);

}  // namespace cohort
