// search_step: walking the pattern, replanning triggers, obstacles on the pattern, repeatability.
#include <gtest/gtest.h>

#include <cmath>

#include "components/leader_planner/search_planner.h"
#include "components/leader_planner/silent_robots.h"

using namespace cohort::planner;

namespace {

const Rect kField{{-6, -4}, {6, 4}};

// A robot that moves exactly along the current path at `speed`.
struct IdealRobot {
  P2 pos;
  std::uint32_t revision = 0;
  std::size_t next = 1;
  void move(const SearchState& s, double speed, double dt) {
    if (s.revision != revision) {
      revision = s.revision;
      next = 1;
    }
    double left = speed * dt;
    while (left > 0 && next < s.path.size()) {
      const P2 to = s.path[next] - pos;
      const double d = norm(to);
      if (d <= left) {
        pos = s.path[next++];
        left -= d;
      } else {
        pos = pos + (left / d) * to;
        left = 0;
      }
    }
  }
};

}  // namespace

TEST(SearchPlanner, FirstStepPlansThroughTheNextLegs) {
  SearchState s;
  SearchConfig c;
  ObstacleMap m(0.4);
  const SearchStep r = search_step(s, c, m, kField, {4.3, -3.1}, 0.0, 1);
  EXPECT_TRUE(r.replanned);
  EXPECT_STREQ(r.reason, "new search");
  EXPECT_EQ(s.revision, 1u);
  // Robot -> (4.8, -2.8) -> (-4.8, -2.8) -> (-4.8, 0): two legs of the lawnmower.
  ASSERT_EQ(s.path.size(), 3u);
  EXPECT_DOUBLE_EQ(s.path[0].x, 4.3);
  EXPECT_DOUBLE_EQ(s.path[1].x, 4.8);
  EXPECT_DOUBLE_EQ(s.path[2].x, -4.8);
  // Nothing changed: the next step keeps the path.
  const SearchStep again = search_step(s, c, m, kField, {4.31, -3.09}, 0.05, 1);
  EXPECT_FALSE(again.replanned);
  EXPECT_EQ(s.revision, 1u);
}

TEST(SearchPlanner, CoversTheWholePatternAroundObstaclesAndStartsAgain) {
  SearchState s;
  SearchConfig c;
  ObstacleMap m(0.4);
  m.add(DiscObstacle{{0, -2.8}, 0.6});         // on the first lane
  m.add(BoxObstacle{{-2, 0}, 0.8, 0.4, 0.5});  // on the second
  IdealRobot robot{{4.3, -3.1}};
  std::vector<bool> visited(6, false);
  double t = 0;
  const double dt = 0.05;
  int ompl = 0;
  for (; t < 80 && s.sweep == 0; t += dt) {
    const SearchStep r = search_step(s, c, m, kField, robot.pos, t, 99);
    ompl += r.ompl_plans;
    ASSERT_FALSE(r.failed) << "t = " << t;
    if (r.replanned) {
      ASSERT_TRUE(m.polyline_free(s.path)) << "t = " << t;
    }
    robot.move(s, 1.0, dt);
    ASSERT_TRUE(m.point_free(robot.pos)) << "t = " << t;
    if (s.sweep == 0) visited[s.next] = true;
  }
  EXPECT_EQ(s.sweep, 1u);
  for (bool v : visited) EXPECT_TRUE(v);
  // The next pass runs across: from the corner where this one ended, along y.
  ASSERT_GE(s.pattern.size(), 2u);
  EXPECT_DOUBLE_EQ(s.pattern[0].x, -4.8);
  EXPECT_DOUBLE_EQ(s.pattern[0].y, 2.8);
  EXPECT_DOUBLE_EQ(s.pattern[1].x, -4.8);
  EXPECT_DOUBLE_EQ(s.pattern[1].y, -2.8);
  EXPECT_GE(ompl, 2);  // both blocked lanes needed OMPL
  // Pattern length 34.4 m plus detours at 1 m/s, less what reaching each of the 6 points within
  // 0.4 m lets the robot cut.
  EXPECT_LT(t, 34.4 * 1.15);
  EXPECT_GT(t, 34.4 - 6 * 2 * 0.4);
}

TEST(SearchPlanner, ReplansWhenAnObstacleAppearsOnThePath) {
  SearchState s;
  SearchConfig c;
  ObstacleMap m(0.4);
  search_step(s, c, m, kField, {4.3, -3.1}, 0.0, 1);
  ASSERT_EQ(s.revision, 1u);
  m.add(DiscObstacle{{0, -2.8}, 0.5});
  const SearchStep r = search_step(s, c, m, kField, {4.3, -3.1}, 0.05, 1);
  EXPECT_TRUE(r.replanned);
  EXPECT_STREQ(r.reason, "path blocked");
  EXPECT_EQ(r.ompl_plans, 1);
  EXPECT_TRUE(m.polyline_free(s.path));
}

TEST(SearchPlanner, ReplansWhenOffThePathOrTheAreaChanges) {
  SearchState s;
  SearchConfig c;
  ObstacleMap m(0.4);
  search_step(s, c, m, kField, {4.3, -3.1}, 0.0, 1);
  const SearchStep off = search_step(s, c, m, kField, {2.0, -1.0}, 0.05, 1);  // 1.8 m off
  EXPECT_STREQ(off.reason, "off path");
  EXPECT_DOUBLE_EQ(s.path[0].x, 2.0);

  const Rect small{{0, 0}, {4, 3}};
  const SearchStep area = search_step(s, c, m, small, {2.0, -1.0}, 0.1, 1);
  EXPECT_STREQ(area.reason, "area changed");
  for (const P2& p : s.pattern) EXPECT_TRUE(small.contains(p));
  EXPECT_EQ(s.next, 0u);
}

TEST(SearchPlanner, PatternPointInsideAnObstacleMovesOut) {
  SearchState s;
  SearchConfig c;
  ObstacleMap m(0.4);
  m.add(DiscObstacle{{-4.8, -2.8}, 0.5});  // on the first lane's far end
  search_step(s, c, m, kField, {4.3, -3.1}, 0.0, 1);
  ASSERT_EQ(s.pattern.size(), 6u);
  EXPECT_TRUE(m.point_free(s.pattern[1]));
  EXPECT_LT(dist(s.pattern[1], {-4.8, -2.8}), 0.9 + 0.1 + 1e-9);
  EXPECT_TRUE(m.polyline_free(s.path));
}

TEST(SearchPlanner, UnreachablePointIsSkippedAndFailuresBackOff) {
  SearchState s;
  SearchConfig c;
  c.max_iterations = 200;
  ObstacleMap m(0.25);
  // Wall the robot into a strip at the right edge, beyond every lane end: nothing is reachable.
  for (double y = -5.5; y <= 5.5; y += 0.3) m.add(DiscObstacle{{5.1, y}, 0.3});
  const P2 robot{5.6, -3.5};
  const SearchStep r = search_step(s, c, m, kField, robot, 0.0, 1);
  EXPECT_TRUE(r.failed);
  EXPECT_GT(r.skipped, 0);
  EXPECT_TRUE(s.path.empty());
  // Within retry_after nothing is attempted again.
  const SearchStep quiet = search_step(s, c, m, kField, robot, 0.2, 1);
  EXPECT_FALSE(quiet.failed);
  EXPECT_EQ(quiet.ompl_plans, 0);
  const SearchStep retry = search_step(s, c, m, kField, robot, 0.6, 1);
  EXPECT_TRUE(retry.failed);
}

TEST(SearchPlanner, StartInsideAnObstacleStepsOutFirst) {
  SearchState s;
  SearchConfig c;
  ObstacleMap m(0.4);
  m.add(DiscObstacle{{4.0, -3.0}, 0.3});
  search_step(s, c, m, kField, {4.3, -3.1}, 0.0, 1);  // 0.32 m from the centre < 0.7
  ASSERT_GE(s.path.size(), 3u);
  EXPECT_TRUE(m.point_free(s.path[1]));
  std::vector<P2> rest(s.path.begin() + 1, s.path.end());
  EXPECT_TRUE(m.polyline_free(rest));
}

TEST(SearchPlanner, SameSeedAndInputsGiveTheSamePaths) {
  auto run = [](std::uint64_t seed) {
    SearchState s;
    SearchConfig c;
    ObstacleMap m(0.4);
    m.add(DiscObstacle{{0, -2.8}, 0.6});
    m.add(DiscObstacle{{1, 0}, 0.6});
    IdealRobot robot{{4.3, -3.1}};
    std::vector<double> trace;
    for (double t = 0; t < 25; t += 0.05) {
      search_step(s, c, m, kField, robot.pos, t, seed);
      robot.move(s, 1.0, 0.05);
      trace.push_back(robot.pos.x);
      trace.push_back(robot.pos.y);
    }
    return trace;
  };
  EXPECT_EQ(run(5), run(5));
  EXPECT_NE(run(5), run(6));
}

TEST(SilentRobots, AMateIsSilentOnceItsStampStopsAdvancing) {
  std::vector<HeardRobot> r;
  for (int k = 0; k <= 10; ++k) {
    const double t = 0.1 * k;
    hear(r, 1, t, {1, 1}, {0, 0}, t);                           // live
    hear(r, 2, std::min(t, 0.3), {2.0 + t, 2}, {1.0, 0.5}, t);  // stamp stops at 0.3
    hear(r, 3, t, {3, 3}, {0, 0}, t);                           // this robot
  }
  const std::vector<SilentReach> s = silent_reaches(r, 3, 1.0, 0.5, 0.8);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_DOUBLE_EQ(s[0].center.x, 2.3);                        // where it was when last heard
  EXPECT_NEAR(s[0].reach, 0.8 * std::hypot(1.0, 0.5), 1e-12);  // as far as its last speed takes it
  EXPECT_TRUE(silent_reaches(r, 3, 0.75, 0.5, 0.8).empty());
}
