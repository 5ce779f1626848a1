// The vision component through the Harness.
#include "components/vision/vision.h"

#include <gtest/gtest.h>

#include <cmath>

#include "framework/core/testing.h"

namespace cohort {
namespace {

msgs::TeamStates team(std::initializer_list<msgs::RobotState> rs) {
  msgs::TeamStates t;
  for (const auto& r : rs) t.robots.push_back(r);
  return t;
}

msgs::RobotState robot(int id, double x, double y, double theta) {
  msgs::RobotState r;
  r.id = id;
  r.pose = {x, y, theta};
  return r;
}

msgs::BallTruth ball(double x, double y) {
  msgs::BallTruth b;
  b.position = {x, y};
  return b;
}

TEST(Vision, ObservesItsOwnRobotsViewExactly) {
  auto h = Harness::of<Vision>({{"id", std::int64_t{2}}});
  h.set("states", team({robot(1, -3, 0, 0), robot(2, 0, -2, 1.0)}));
  h.set("ball", ball(0, 0));
  h.step(0.4);
  const auto* o = h.out<msgs::Observation>("observation");
  ASSERT_NE(o, nullptr);
  EXPECT_EQ(o->robot_id, 2);
  EXPECT_TRUE(o->visible);
  EXPECT_NEAR(o->d, 2.0, 1e-12);
  EXPECT_NEAR(o->phi, std::acos(-1.0) / 2 - 1.0, 1e-12);
  EXPECT_NEAR(o->position.x, 0.0, 1e-12);
  EXPECT_NEAR(o->position.y, 0.0, 1e-12);
  // Line of sight along +y: along-sight variance K1 d^2 in yy, K2 d across in xx.
  EXPECT_NEAR(o->covariance.yy, 0.01 * 4, 1e-12);
  EXPECT_NEAR(o->covariance.xx, 0.0012 * 2, 1e-12);
  EXPECT_DOUBLE_EQ(o->stamp, 0.4);
}

TEST(Vision, TeammateInTheWayHidesTheBall) {
  auto h = Harness::of<Vision>({{"id", std::int64_t{1}}});
  h.set("states", team({robot(1, -3, 0, 0), robot(2, -1.5, 0.1, 0)}));
  h.set("ball", ball(0, 0));
  h.step(0.0);
  EXPECT_FALSE(h.out<msgs::Observation>("observation")->visible);
  h.set("states", team({robot(1, -3, 0, 0), robot(2, -1.5, 0.6, 0)}));
  h.step();
  EXPECT_TRUE(h.out<msgs::Observation>("observation")->visible);
}

TEST(Vision, ObstacleInTheWayHidesTheBall) {
  auto h = Harness::of<Vision>({{"id", std::int64_t{1}}});
  h.set("states", team({robot(1, -3, 0, 0)}));
  h.set("ball", ball(0, 0));
  msgs::Obstacles obs;
  obs.discs.push_back({{-1.5, 0.0}, 0.3});
  h.set("obstacles", obs);
  h.step(0.0);
  EXPECT_FALSE(h.out<msgs::Observation>("observation")->visible);
}

// An obstacle that cannot be placed hides nothing: left out with a counted warning, as by every
// family that reads obstacles; the good ones still hide the ball.
TEST(Vision, ABadObstacleIsLeftOutWithACountedWarning) {
  const char* what = "vision: an obstacle with a non-finite value or a negative size was ignored";
  auto h = Harness::of<Vision>({{"id", std::int64_t{1}}});
  h.set("states", team({robot(1, -3, 0, 0)}));
  h.set("ball", ball(0, 0));
  msgs::Obstacles obs;
  obs.discs.push_back({{-1.5, 0.0}, std::nan("")});
  h.set("obstacles", obs);
  msgs::Boxes boxes;
  boxes.items.push_back({{-1.5, 0.0}, -0.5, 0.5, 0.0});
  h.set("boxes", boxes);
  h.step(0.0);
  EXPECT_TRUE(h.out<msgs::Observation>("observation")->visible);
  EXPECT_EQ(h.warnings(what), 1u);
  boxes.items.push_back({{-1.5, 0.0}, 0.5, 0.5, 0.0});
  h.set("boxes", boxes);
  h.step();
  EXPECT_FALSE(h.out<msgs::Observation>("observation")->visible) << "the good box hides the ball";
  EXPECT_EQ(h.warnings(what), 2u);
}

TEST(Vision, NothingToSeeWithoutABallOrItsOwnState) {
  auto h = Harness::of<Vision>({{"id", std::int64_t{3}}});
  h.set("states", team({robot(1, -3, 0, 0)}));
  h.set("ball", ball(0, 0));
  h.step(0.0);
  EXPECT_FALSE(h.out<msgs::Observation>("observation")->visible);
  EXPECT_EQ(h.warnings("vision: no state for this robot yet"), 1u);
  auto g = Harness::of<Vision>({{"id", std::int64_t{1}}});
  g.set("states", team({robot(1, -3, 0, 0)}));
  msgs::BallTruth gone = ball(0, 0);
  gone.present = false;
  g.set("ball", gone);
  g.step(0.0);
  EXPECT_FALSE(g.out<msgs::Observation>("observation")->visible);
}

TEST(Vision, NoiseIsSeededFromTheInstance) {
  const ParamValues p = {{"id", std::int64_t{1}}, {"noise", true}};
  auto a = Harness::of<Vision>(p, 11);
  auto b = Harness::of<Vision>(p, 11);
  auto c = Harness::of<Vision>(p, 12);
  for (Harness* h : {&a, &b, &c}) {
    h->set("states", team({robot(1, -3, 0, 0)}));
    h->set("ball", ball(0, 0));
    h->step(0.0);
  }
  const double da = a.out<msgs::Observation>("observation")->d;
  EXPECT_EQ(da, b.out<msgs::Observation>("observation")->d);
  EXPECT_NE(da, c.out<msgs::Observation>("observation")->d);
  EXPECT_NE(da, 3.0);
  EXPECT_NEAR(da, 3.0, 5 * 0.1 * 3.0);  // sigma_d = sqrt(K1) d = 0.3 m
}

}  // namespace
}  // namespace cohort
