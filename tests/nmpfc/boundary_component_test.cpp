// The nmpfc component's boxes input and walls parameter through the Harness: a box or a wall
// near the robot is charged in (18f), a malformed `walls` is refused by name, a box with NaN or a
// negative size is left out with a counted warning, like any obstacle it cannot place.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "components/msgs/boxes.h"
#include "components/nmpfc/nmpfc_component.h"
#include "framework/core/testing.h"

using namespace cohort;
using cohort::nmpfc::NmpfcComponent;

namespace {

msgs::TeamStates alone(double x, double y) {
  msgs::TeamStates t;
  msgs::RobotState r;
  r.id = 1;
  r.pose = {x, y, 0};
  t.robots.push_back(r);
  return t;
}

msgs::TargetEstimate ball(double x, double y) {
  msgs::TargetEstimate e;
  e.visible = true;
  e.position = {x, y};
  return e;
}

msgs::Boxes one_box(double cx, double cy, double sx, double sy) {
  msgs::Boxes b;
  b.items.push_back(msgs::Box{{cx, cy}, sx, sy, 0.0});
  return b;
}

double obstacle_term(Harness& h) {
  h.step();
  const auto* plan = h.out<msgs::NmpfcPlan>("plan");
  EXPECT_EQ(plan->status, msgs::NmpfcStatus::Solved);
  return plan->terms.obstacles;
}

}  // namespace

TEST(NmpfcBoundaryComponent, ABoxOnTheBoxesInputIsAvoided) {
  Harness h = Harness::of<NmpfcComponent>({{"id", std::int64_t{1}}});
  h.set("team", alone(0, 0));
  h.set("target", ball(4, 0));
  EXPECT_EQ(obstacle_term(h), 0);
  h.set("boxes", one_box(1.0, 0.0, 0.4, 2.0));         // its edge 0.8 m ahead, between robot and ball
  EXPECT_GT(obstacle_term(h), 500 * (1 - 0.8 / 1.5));  // at least step 1's share, 7 steps charged
}

TEST(NmpfcBoundaryComponent, TheWallsParameterNamesTheField) {
  Harness h =
      Harness::of<NmpfcComponent>({{"id", std::int64_t{1}}, {"walls", std::vector<double>{-6, -4, 6, 4}}});
  h.set("team", alone(5.5, 0));  // 0.5 m from the east wall
  h.set("target", ball(4.5, 0));
  EXPECT_GT(obstacle_term(h), 0);
  Harness none = Harness::of<NmpfcComponent>({{"id", std::int64_t{1}}});
  none.set("team", alone(5.5, 0));
  none.set("target", ball(4.5, 0));
  EXPECT_EQ(obstacle_term(none), 0);
  for (const auto& bad : {std::vector<double>{-6, -4, 6}, std::vector<double>{6, -4, -6, 4}}) {
    try {
      Harness::of<NmpfcComponent>({{"id", std::int64_t{1}}, {"walls", bad}});
      ADD_FAILURE() << "accepted a malformed walls";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("walls"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("x_min < x_max"), std::string::npos) << e.what();
    }
  }
}

TEST(NmpfcBoundaryComponent, ABoxThatCannotBePlacedIsLeftOut) {
  const char* what = "nmpfc: an obstacle with a non-finite value or a negative size was ignored";
  Harness h = Harness::of<NmpfcComponent>({{"id", std::int64_t{1}}});
  h.set("team", alone(0, 0));
  h.set("target", ball(4, 0));
  h.step();
  std::size_t count = 0;
  for (const msgs::Boxes& bad :
       {one_box(std::numeric_limits<double>::quiet_NaN(), 0.0, 0.4, 2.0), one_box(1.0, 0.0, -0.4, 2.0)}) {
    h.set("boxes", bad);
    EXPECT_EQ(obstacle_term(h), 0) << "the box is not there";
    EXPECT_EQ(h.out<msgs::NmpfcPlan>("plan")->warnings, std::uint32_t{msgs::kNmpfcObstacleNotFinite});
    EXPECT_EQ(h.warnings(what), ++count);
  }
}
