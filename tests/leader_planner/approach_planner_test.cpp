// The Track-mode detour (approach_planner.h): when the line to the target is blocked, its
// carrot, when it replans, when it ends, that it is deterministic.
#include <gtest/gtest.h>

#include "components/leader_planner/approach_planner.h"

using namespace cohort::planner;

namespace {

// The barrier of graphs/target_loss/ball_occluded.yaml: discs of 0.3 m at x = -2, y = -2.5..2.5
// every 0.5 m but y = 0, a gap of 0.4 m a footprint of 0.4 m radius cannot pass.
ObstacleMap barrier() {
  ObstacleMap map(0.4);
  for (double y : {-2.5, -2.0, -1.5, -1.0, -0.5, 0.5, 1.0, 1.5, 2.0, 2.5})
    map.add(DiscObstacle{{-2.0, y}, 0.3});
  return map;
}

const Rect kField{{-6, -4}, {6, 4}};

}  // namespace

TEST(ApproachPlanner, TheLineIsJudgedUpToDValShortOfTheTarget) {
  ObstacleMap map(0.4);
  map.add(DiscObstacle{{0, 0}, 0.5});
  EXPECT_FALSE(line_clear(map, {-3, 0}, {3, 0}, 1.2));
  // The place 1.2 m short of (2.5, 0) is (1.3, 0): the way there still crosses the disc.
  EXPECT_FALSE(line_clear(map, {-3, 0}, {2.5, 0}, 1.2));
  // (0, 3) from (-3, 0): the place is (-0.85, 2.15), the line passes 2.12 m from the disc's centre.
  EXPECT_TRUE(line_clear(map, {-3, 0}, {0, 3}, 1.2));
  // A target just behind the disc, its place in front of it: clear.
  EXPECT_TRUE(line_clear(map, {-3, 0}, {0.4, 0}, 2.3));
  EXPECT_TRUE(line_clear(map, {-3, 0}, {-2, 0}, 1.2));  // within D_val
}

TEST(ApproachPlanner, TheCarrotIsLookaheadAlongThePathFromTheRobotsProjection) {
  const Polyline path{{0, 0}, {2, 0}, {2, 2}};
  const P2 a = carrot(path, {0.5, 0.3}, 1.0);
  EXPECT_DOUBLE_EQ(a.x, 1.5);
  EXPECT_DOUBLE_EQ(a.y, 0.0);
  const P2 b = carrot(path, {0.5, 0.3}, 2.0);  // round the corner: 1.5 m to it, 0.5 m on
  EXPECT_DOUBLE_EQ(b.x, 2.0);
  EXPECT_DOUBLE_EQ(b.y, 0.5);
  const P2 c = carrot(path, {0.5, 0.3}, 10.0);
  EXPECT_DOUBLE_EQ(c.x, 2.0);
  EXPECT_DOUBLE_EQ(c.y, 2.0);
}

TEST(ApproachPlanner, BehindTheGapADetourRoundTheBarrierUntilTheLineIsClear) {
  const ObstacleMap map = barrier();
  ApproachConfig c;
  ApproachState s;
  const P2 robot{-3.7, 0}, ball{2.2, 0};
  const ApproachStep first = approach_step(s, c, map, kField, robot, ball, 0.0, 7);
  ASSERT_TRUE(first.detour);
  EXPECT_TRUE(first.replanned);
  EXPECT_TRUE(first.ompl);
  EXPECT_TRUE(map.polyline_free(s.path));
  EXPECT_DOUBLE_EQ(s.path.front().x, robot.x);
  EXPECT_DOUBLE_EQ(s.path.back().x, ball.x);
  // Round an end of the barrier (|y| > 2.8 + 0.4 where it crosses x = -2), never through the gap.
  bool round_an_end = false;
  for (std::size_t i = 1; i < s.path.size(); ++i) {
    const P2 a = s.path[i - 1], b = s.path[i];
    if ((a.x - -2.0) * (b.x - -2.0) <= 0 && a.x != b.x) {
      const double y = a.y + (b.y - a.y) * (-2.0 - a.x) / (b.x - a.x);
      round_an_end = std::fabs(y) >= 3.2 - 1e-6;
    }
  }
  EXPECT_TRUE(round_an_end);
  EXPECT_NEAR(dist(first.waypoint, robot), c.lookahead, 1e-9);  // the first leg is longer than 1 m
  const std::uint32_t revision = s.revision;

  // The same inputs, or the robot on its way along the path: no replan, the carrot moves on.
  const ApproachStep again = approach_step(s, c, map, kField, robot, ball, 0.1, 7);
  EXPECT_FALSE(again.replanned);
  EXPECT_DOUBLE_EQ(again.waypoint.x, first.waypoint.x);
  EXPECT_DOUBLE_EQ(again.waypoint.y, first.waypoint.y);
  const P2 on = s.path[0] + 0.5 * (s.path[1] - s.path[0]);
  const ApproachStep moving = approach_step(s, c, map, kField, on, ball, 0.2, 7);
  EXPECT_FALSE(moving.replanned);
  EXPECT_TRUE(moving.detour);
  EXPECT_EQ(s.revision, revision);

  // The target moved more than replan_shift: a new path to it.
  const ApproachStep moved = approach_step(s, c, map, kField, robot, {2.2, 1.0}, 0.3, 7);
  EXPECT_TRUE(moved.replanned);
  EXPECT_DOUBLE_EQ(s.path.back().y, 1.0);

  // Past the barrier the line is clear: no detour, the path is dropped.
  const ApproachStep clear = approach_step(s, c, map, kField, {-1.0, 0.2}, ball, 0.4, 7);
  EXPECT_FALSE(clear.detour);
  EXPECT_TRUE(s.path.empty());
}

TEST(ApproachPlanner, NoWayRoundIsAFailureThatBacksOff) {
  ObstacleMap map(0.4);
  map.add(DiscObstacle{{2, 0}, 3.0});  // the target deep inside an obstacle, no free point near it
  ApproachConfig c;
  ApproachState s;
  const ApproachStep a = approach_step(s, c, map, {{-10, -10}, {10, 10}}, {-5, 0}, {2, 0}, 0.0, 1);
  EXPECT_TRUE(a.failed);
  EXPECT_FALSE(a.detour);
  const ApproachStep b = approach_step(s, c, map, {{-10, -10}, {10, 10}}, {-5, 0}, {2, 0}, 0.2, 1);
  EXPECT_FALSE(b.replanned);  // waits retry_after = 0.5 s
  const ApproachStep d = approach_step(s, c, map, {{-10, -10}, {10, 10}}, {-5, 0}, {2, 0}, 0.6, 1);
  EXPECT_TRUE(d.replanned);
}

TEST(ApproachPlanner, SameSeedSamePath) {
  const ObstacleMap map = barrier();
  ApproachConfig c;
  ApproachState a, b;
  approach_step(a, c, map, kField, {-3.7, 0.1}, {2.2, 0}, 0.0, 11);
  approach_step(b, c, map, kField, {-3.7, 0.1}, {2.2, 0}, 0.0, 11);
  ASSERT_EQ(a.path.size(), b.path.size());
  for (std::size_t i = 0; i < a.path.size(); ++i) {
    EXPECT_EQ(a.path[i].x, b.path[i].x);
    EXPECT_EQ(a.path[i].y, b.path[i].y);
  }
}
