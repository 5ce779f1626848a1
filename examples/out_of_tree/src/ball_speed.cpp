#include "ball_speed.h"

#include <cmath>

namespace ball_monitor {

BallSpeedMonitor::BallSpeedMonitor(cohort::Builder& b)
    : ball_(b.input<cohort::msgs::BallTruth>("ball", "the ball (omni_plant.ball)")),
      out_(b.output<BallSpeed>("speed", "raw and filtered ball speed")),
      time_constant_(
          b.real("time_constant").unit("s").range(0, 100).doc("low-pass time constant (0: none)").def(0.2)),
      limit_(b.real("limit").unit("m/s").range(0, 100).doc("speed above which over_limit is set").def(3.0)),
      filtered_(b.state<double>("filtered", 0.0, "filtered speed [m/s]")) {
  b.rate(50);
}

void BallSpeedMonitor::step(cohort::Context& ctx) const {
  const cohort::msgs::BallTruth* ball = ctx.get(ball_);
  if (!ball || !ball->present) return;
  const double raw = std::hypot(ball->velocity.x, ball->velocity.y);
  double& filtered = ctx.state(filtered_);
  // Exact discretisation of the first-order lag over one period.
  const double a = time_constant_ > 0 ? 1.0 - std::exp(-ctx.period() / time_constant_) : 1.0;
  filtered += a * (raw - filtered);
  BallSpeed& out = ctx.write(out_);
  out.raw = raw;
  out.filtered = filtered;
  out.over_limit = filtered > limit_;
  if (out.over_limit) ctx.warn("ball faster than the limit");
}

}  // namespace ball_monitor
