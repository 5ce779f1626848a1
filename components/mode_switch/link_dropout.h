// Scenario aids for a robot that falls silent (its process dies, its link drops): relays that
// withhold what that robot publishes over a time window. In one simulated process every robot's
// state comes from the plant, so "the leader stops publishing" has to be modelled on the way
// from the plant to its mates. Across processes DDS liveliness is to do the same (there is no DDS
// bridge yet).
#pragma once

#include "components/msgs/robot.h"
#include "framework/core/context.h"

namespace cohort {

/// Relays the team's states; on [at, until) robot `robot` is silent: its entry is left out
/// (`drop`) or repeated as last heard, stamp included (`freeze`).
class TeamDropout : public Component {
 public:
  explicit TeamDropout(Builder& b);
  void step(Context& ctx) const override;

 private:
  InputPort<msgs::TeamStates> in_;
  OutputPort<msgs::TeamStates> out_;
  StateHandle<msgs::RobotState> last_;
  std::int32_t robot_ = 0;
  double at_ = 0, until_ = 0;
  bool freeze_ = false;
};

/// Relays velocity commands (the newest of its connections), except on [at, until): a silent
/// robot's controllers send nothing (the plant then stops the robot after its command timeout).
class CmdDropout : public Component {
 public:
  explicit CmdDropout(Builder& b);
  void step(Context& ctx) const override;

 private:
  InputPort<msgs::BodyVelocity> in_;
  OutputPort<msgs::BodyVelocity> out_;
  StateHandle<std::uint64_t> seen_;
  double at_ = 0, until_ = 0;
};

}  // namespace cohort
