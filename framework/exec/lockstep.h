// Lockstep: processes of a split graph (framework/exec/partition.h) advancing together on the
// simulated clock so that they compute exactly what the whole graph computes in one process.
//
// Each process runs its part at full speed and waits only when a component is about to read
// an output of another process that it does not have yet. Its Inbox is the source of those
// external channels, on demand (Source::settle): before a consumer steps at tick k it needs the
// producer's last step at or before k (when the producer comes first in the tick) or before k
// (when it comes after), and stages the latest sample of that step or earlier. That step is
// known to be complete when a sample stamped at or after it has arrived (a producer publishes
// at most one sample per output per step, and a transport delivers one writer's samples in
// order), or when the producer's process reports at least that many steps and the inbox holds
// every sample the report counts (a step may publish nothing). A process sends its Report just
// before it waits and once when its run ends; so no message is sent for a tick on which nobody
// waits, and processes never wait on each other in a circle, since every process steps in the
// whole graph's order and reports all it has done before it waits.
//
// This file knows no transport: a transport (framework/dds) carries the Outbox's samples to the
// consumers' Inboxes and each process's Report to its peers, from any thread.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "framework/core/io.h"
#include "framework/exec/executor.h"
#include "framework/exec/partition.h"

namespace cohort::lockstep {

/// What a process has done, for its peers: per topic it exports (Plan::exports order), the
/// steps its producer completed and the samples published.
struct Report {
  std::vector<std::uint64_t> steps;
  std::vector<std::uint64_t> samples;
};

/// The cross-process topics of one process, from the whole graph (the same on every process).
struct Plan {
  std::string process;
  std::vector<CrossTopic> exports;  ///< produced here, read by other processes
  std::vector<CrossTopic> imports;  ///< produced by other processes, read here
  /// imports[i]'s index among its producing process's exports (what that process's Report
  /// is indexed by).
  std::vector<std::size_t> import_rank;
  std::vector<std::string> senders;    ///< processes whose Reports this one needs
  std::vector<std::string> receivers;  ///< processes that need this one's Reports
};

/// The plan of `process` in `whole` (which must have passed validation).
Plan make_plan(const GraphSpec& whole, const std::string& process, const Registry& registry);

/// Takes the exported topics' samples out of a process's executor and counts them.
class Outbox final : public Sink {
 public:
  /// Called on the loop thread with plan.exports' index and the sample (valid during the call).
  using Send = std::function<void(std::size_t topic, const Slot& sample)>;
  /// Subscribes to the exported topics of `ex`, which runs partition(whole, plan.process).
  Outbox(Executor& ex, const Plan& plan, Send send);
  void on_sample(const Topic& topic, const Slot& sample) override;
  /// What this process has done so far. Loop thread only, between steps.
  Report report() const;

 private:
  Executor& ex_;
  Send send_;
  std::vector<int> producer_;                   // exports' producing instance
  std::map<int, std::size_t> export_of_topic_;  // executor topic index -> exports index
  std::vector<std::uint64_t> samples_;
};

/// Provides a process's imported channels on demand (see the file comment).
class Inbox final : public Source {
 public:
  /// Called on the loop thread just before the inbox waits: send this process's Report now.
  using BeforeWait = std::function<void()>;
  /// `stop`, when set, ends a wait early (the run is being stopped).
  Inbox(Executor& ex, const Plan& plan, BeforeWait before_wait, const std::atomic<bool>* stop = nullptr);
  /// Any thread: a sample of plan.imports[topic] stamped stamp_ns [ns]; `msg` points at a
  /// message of the topic's type, copied.
  void deliver(std::size_t topic, std::int64_t stamp_ns, const void* msg);
  /// Any thread: the latest Report of process `from` (older ones may be ignored).
  void report(const std::string& from, const Report& r);
  /// Any thread: the run cannot go on (a peer is gone); the waiting settle throws `why`.
  void fail(const std::string& why);
  /// Samples delivered so far per import [count], for a transport's end-of-run summary.
  std::vector<std::uint64_t> delivered() const;

  void advance_to(std::int64_t) override {}
  void settle(Inlet& inlet, std::int64_t now_ns, bool this_tick) override;

 private:
  struct Channel {
    CrossTopic topic;
    std::size_t rank = 0;  // index in the producing process's Report
    Inlet* inlet = nullptr;
    std::deque<std::pair<std::int64_t, std::unique_ptr<Slot>>> queue;  // (stamp, sample), in order
    std::int64_t newest_ns = -1;                                       // newest stamp delivered
    std::uint64_t received = 0;
    std::uint64_t settled_steps = 0;  // steps of the producer known complete and staged
  };
  bool complete(const Channel& c, std::uint64_t steps) const;
  void stage(Channel& c, std::int64_t upto_ns);
  void wait_until_complete(Channel& c, std::uint64_t steps);

  std::int64_t step_ns_;
  BeforeWait before_wait_;
  const std::atomic<bool>* stop_;
  std::deque<Channel> channels_;  // a deque: Channel does not move
  std::map<const Inlet*, std::size_t> by_inlet_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::map<std::string, Report> reports_;
  std::string failure_;
};

}  // namespace cohort::lockstep
