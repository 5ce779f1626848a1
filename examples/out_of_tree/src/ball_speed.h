// ball_speed: low-pass filters the ball's speed and flags when it is above a limit.
#pragma once

#include "ball_speed_msg.h"
#include "components/msgs/target.h"
#include "framework/core/component.h"
#include "framework/core/context.h"

namespace ball_monitor {

class BallSpeedMonitor : public cohort::Component {
 public:
  explicit BallSpeedMonitor(cohort::Builder& b);
  void step(cohort::Context& ctx) const override;

 private:
  cohort::InputPort<cohort::msgs::BallTruth> ball_;
  cohort::OutputPort<BallSpeed> out_;
  double time_constant_;                  ///< [s]
  double limit_;                          ///< [m/s]
  cohort::StateHandle<double> filtered_;  ///< [m/s]
};

}  // namespace ball_monitor
