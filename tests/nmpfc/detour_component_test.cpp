// The nmpfc component's `detour` input (README decision 12) through the Harness: in Track mode an
// active detour makes the robot head for its waypoint instead of the target, an inactive one (or
// the `detour` flag off, or Follow mode) leaves cost (18) as it was.
#include <gtest/gtest.h>

#include <cmath>

#include "components/msgs/path.h"
#include "components/nmpfc/nmpfc_component.h"
#include "framework/core/testing.h"

using namespace cohort;
using cohort::nmpfc::NmpfcComponent;

namespace {

msgs::TeamStates alone() {
  msgs::TeamStates t;
  msgs::RobotState r;
  r.id = 1;
  r.pose = {0, 0, 0};
  t.robots.push_back(r);
  return t;
}

msgs::TargetEstimate ball() {
  msgs::TargetEstimate e;
  e.visible = true;
  e.position = {4, 0};
  return e;
}

msgs::Detour detour(bool active) {
  msgs::Detour d;
  d.robot_id = 1;
  d.active = active;
  d.waypoint = {0, 1};  // a quarter turn left of the ball
  return d;
}

// The first predicted move's direction from the plan [rad, world frame].
double heading_of_motion(Harness& h) {
  h.step();
  const auto* plan = h.out<msgs::NmpfcPlan>("plan");
  EXPECT_EQ(plan->status, msgs::NmpfcStatus::Solved);
  const auto& q = plan->trajectory;
  return std::atan2(q[q.size() - 1].y - q[0].y, q[q.size() - 1].x - q[0].x);
}

}  // namespace

TEST(NmpfcDetour, AnActiveDetourLeadsToItsWaypoint) {
  const double kPi = std::acos(-1.0);
  Harness plain = Harness::of<NmpfcComponent>({{"id", std::int64_t{1}}});
  plain.set("team", alone());
  plain.set("target", ball());
  const double to_ball = heading_of_motion(plain);
  EXPECT_NEAR(to_ball, 0.0, 0.1);  // straight at the ball, 4 m away

  Harness h = Harness::of<NmpfcComponent>({{"id", std::int64_t{1}}});
  h.set("team", alone());
  h.set("target", ball());
  h.set("detour", detour(true));
  EXPECT_NEAR(heading_of_motion(h), kPi / 2, 0.3);  // toward (0, 1), within 17 degrees over the horizon
  const auto* plan = h.out<msgs::NmpfcPlan>("plan");
  EXPECT_EQ(plan->mode, msgs::FormationMode::Track);
  EXPECT_EQ(plan->terms.covariance, 0.0);  // no (18a) or spread round a waypoint

  Harness off = Harness::of<NmpfcComponent>({{"id", std::int64_t{1}}});
  off.set("team", alone());
  off.set("target", ball());
  off.set("detour", detour(false));
  EXPECT_EQ(heading_of_motion(off), to_ball);  // inactive: cost (18) exactly

  Harness ignored = Harness::of<NmpfcComponent>({{"id", std::int64_t{1}}, {"detour", false}});
  ignored.set("team", alone());
  ignored.set("target", ball());
  ignored.set("detour", detour(true));
  EXPECT_EQ(heading_of_motion(ignored), to_ball);

  msgs::Detour other = detour(true);
  other.robot_id = 2;  // another robot's detour is not ours
  Harness wrong = Harness::of<NmpfcComponent>({{"id", std::int64_t{1}}});
  wrong.set("team", alone());
  wrong.set("target", ball());
  wrong.set("detour", other);
  EXPECT_EQ(heading_of_motion(wrong), to_ball);
}
