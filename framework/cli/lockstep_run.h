// `cohort run GRAPH --process NAME` on the simulated clock: one process of a split graph in
// lockstep with the others (the rule: framework/exec/lockstep.h), carried over DDS
// (framework/dds/lockstep_link.h). Kept out of cmd_run.cpp so that the run command stays one page.
//
//   LockstepRun l(dds, whole, name, reg, ex, signals);   // ex runs the process's part of whole
//   if (!l.start(timeout_s)) ...;                        // the start barrier
//   ex.run(...);
//   l.finish(dds::RunState::Finished);                    // or Stopped, Failed
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "framework/cli/dds_run.h"
#include "framework/cli/run_support.h"
#include "framework/cli/split_process.h"
#include "framework/exec/lockstep.h"

namespace cohort {

namespace dds {
class LockstepLink;
}  // namespace dds

class LockstepRun final : public SplitProcess {
 public:
  /// Creates the DDS participant and the link, and the lockstep Outbox and Inbox of `ex`, which
  /// runs the part of `whole` (with_main_process applied) that `process` runs. A peer that was
  /// stopped stops this run through `signals`. Throws std::runtime_error when Cyclone refuses.
  LockstepRun(const DdsRunArgs& dds, const GraphSpec& whole, const std::string& process,
              const Registry& registry, Executor& ex, const StopOnSignal& signals);
  ~LockstepRun() override;
  LockstepRun(const LockstepRun&) = delete;
  LockstepRun& operator=(const LockstepRun&) = delete;

  bool start(double timeout_s) override;
  void finish(dds::RunState end) override;
  /// Also how often this process waited on its peers.
  void report(bool quiet, double sim_s) const override;

 private:
  /// Before each tick: reports when a producer's last step published nothing on an export.
  class Reporter;
  void send(std::size_t i, const Slot& sample);
  void tell_peers();

  lockstep::Plan plan_;
  const StopOnSignal& signals_;
  Executor& ex_;
  std::unique_ptr<dds::DdsParticipant> participant_;
  std::unique_ptr<lockstep::Outbox> outbox_;
  std::unique_ptr<lockstep::Inbox> inbox_;
  std::unique_ptr<dds::LockstepLink> link_;
  std::unique_ptr<Reporter> reporter_;
  std::uint64_t waits_ = 0;
  std::uint64_t reports_ = 0;
};

}  // namespace cohort
