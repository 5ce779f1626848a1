// mode_switch: one per robot; decides the formation mode (track the target or follow the leader)
// and who leads, from the fused target estimate and the team's states (see mode_machine.h).
#pragma once

#include "components/mode_switch/mode_machine.h"
#include "components/msgs/mode.h"
#include "components/msgs/robot.h"
#include "components/msgs/target.h"
#include "framework/core/context.h"

namespace cohort {

class ModeSwitch : public Component {
 public:
  explicit ModeSwitch(Builder& b);
  void step(Context& ctx) const override;

 private:
  InputPort<msgs::TargetEstimate> target_;
  InputPort<msgs::TeamStates> team_;
  OutputPort<msgs::Mode> mode_;
  OutputPort<msgs::ModeSwitch> switches_;
  StateHandle<modes::ModeState> state_;
  modes::ModeConfig config_;
};

}  // namespace cohort
