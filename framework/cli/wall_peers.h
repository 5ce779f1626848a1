// `cohort run GRAPH --process NAME` on the wall clock: the DDS bridge (framework/cli/dds_run.h)
// carries the data on latest-value topics and each process paces itself; this adds the processes'
// statuses (framework/dds/lockstep_link.h without topics): a start barrier, so that the team's
// clocks start together, a process stopped stops the others, and a peer that fails or is lost is
// reported while the run goes on without it (a restarted one is heard again).
#pragma once

#include <memory>
#include <string>

#include "framework/cli/dds_run.h"
#include "framework/cli/run_support.h"
#include "framework/cli/split_process.h"

namespace cohort {

namespace dds {
class LockstepLink;
}  // namespace dds

class WallPeers final : public SplitProcess {
 public:
  /// `whole` with with_main_process applied or not; throws std::runtime_error when Cyclone refuses.
  WallPeers(const DdsRunArgs& dds, const GraphSpec& whole, const std::string& process,
            const Registry& registry, const StopOnSignal& signals);
  ~WallPeers() override;
  bool start(double timeout_s) override;
  void finish(dds::RunState end) override;
  void report(bool, double) const override {}

 private:
  const StopOnSignal& signals_;
  std::unique_ptr<dds::DdsParticipant> participant_;
  std::unique_ptr<dds::LockstepLink> link_;
};

}  // namespace cohort
