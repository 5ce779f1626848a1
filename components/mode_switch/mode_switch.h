// mode_switch: one per robot; decides the formation mode (track the target or follow the leader)
// and who leads, from the fused target estimate and the team's states (see mode_machine.h).
#pragma once

#include <cstdint>
#include <vector>
#include "components/mode_switch/mode_machine.h"
#include "components/msgs/mode.h"
#include "components/msgs/robot.h"
#include "components/msgs/target.h"

#include "framework/core/context.h"

namespace cohort {

/// What this robot heard of each mate's camera (one entry per connection of `mates`).
struct MateBeat {
  std::uint64_t seq = 0;  ///< the camera's publish count at its newest frame
  double last = 0;        ///< stamp of its newest frame [s]
  double period = 0;      ///< between its two newest frames [s] (0: one frame so far)
};

class ModeSwitch : public Component {
 public:
  explicit ModeSwitch(Builder& b);
  void step(Context& ctx) const override;

 private:
  /// Each member's newest stamp as this robot heard it [s] (see the `mates` input).
  std::vector<modes::MemberView> members(Context& ctx, const msgs::TeamStates& team) const;
  InputPort<msgs::TargetEstimate> target_;
  InputPort<msgs::TeamStates> team_;
  InputPort<msgs::Observation> mates_;
  OutputPort<msgs::Mode> mode_;
  OutputPort<msgs::ModeSwitch> switches_;
  StateHandle<modes::ModeState> state_;
  StateHandle<std::vector<MateBeat>> beats_;
  modes::ModeConfig config_;
};

}  // namespace cohort
