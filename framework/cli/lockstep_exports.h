// What a lockstep process (framework/cli/lockstep_run.h) sends of its exported topics, and when it
// reports, so that its peers get what they read and little else.
//
// - A sample is sent when some consumer reads it as its latest before the producer's next step
//   (framework/exec/consumer_reads.h); otherwise it is held, and dropped when the producer's next
//   sample supersedes it, or sent once the producer has stepped on without one and a read then
//   sees it. Sim 1's plant publishes its states every 10 ms; the robots read them every 40 and
//   100 ms, so about a third are sent. The counts in a report are the samples sent, which is what
//   a peer's inbox receives.
// - The lockstep rule reports only before a wait. A producer whose step publishes nothing on an
//   export (plant.obstacles, published once a second) would then leave the topic's consumers
//   waiting until this process itself waits, idle while it computes. So before each tick, and
//   before a wait, a report goes out when the producer of an export has stepped past its last
//   sample sent since the last report, on a step that some consumer reads; otherwise the samples
//   tell the peers as much (robots, whose cameras and controllers publish on every step and are
//   read on every step, never report).
// Held samples are looked at again before every report, so a report never says a step is done
// while a sample some read needs from it is still held.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "framework/core/io.h"
#include "framework/exec/consumer_reads.h"
#include "framework/exec/executor.h"
#include "framework/exec/lockstep.h"

namespace cohort {

/// A source that provides nothing: Source::advance_to is the executor's call before each tick.
class LockstepExports final : public Source {
 public:
  using Send = std::function<void(std::size_t i, const Slot& sample)>;
  using Report = std::function<void()>;
  /// `reads`: consumer_reads() of plan.exports. `send` writes a sample of plan.exports[i];
  /// `report` publishes the process's report (with sent() as its sample counts).
  LockstepExports(Executor& ex, const lockstep::Plan& plan, std::vector<TopicReads> reads, Send send,
                  Report report);
  ~LockstepExports() override;

  /// Loop thread: a sample of plan.exports[i] was published.
  void published(std::size_t i, const Slot& sample);
  /// Loop thread, before a wait: sends the held samples a read now sees, then reports if that
  /// tells a consumer anything.
  void before_wait();
  /// Samples sent per export.
  std::vector<std::uint64_t> sent() const;
  /// Samples held back and never sent, in all.
  std::uint64_t dropped() const { return dropped_; }

  void advance_to(std::int64_t now_ns) override;

 private:
  struct Export;
  void release();
  bool report_needed() const;
  void report();
  Executor& ex_;
  Send send_;
  Report report_;
  std::vector<std::unique_ptr<Export>> exports_;
  std::uint64_t dropped_ = 0;
};

}  // namespace cohort
