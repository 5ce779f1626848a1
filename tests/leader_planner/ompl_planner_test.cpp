// plan_path: straight when free, collision-free detours, failure modes, and repeatability.
#include <gtest/gtest.h>

#include <ompl/util/RandomNumbers.h>

#include <chrono>
#include <cmath>

#include "components/leader_planner/ompl_planner.h"

using namespace cohort::planner;

namespace {

const Rect kField{{-6, -4}, {6, 4}};

// A wall of discs across x = 0 from y = -4.5 to y = 2 (a gap above), and a box below the gap.
ObstacleMap wall_map() {
  ObstacleMap m(0.35);
  for (double y = -4.5; y <= 2.0; y += 0.4) m.add(DiscObstacle{{0, y}, 0.3});
  m.add(BoxObstacle{{3, 2.5}, 0.5, 1.0, 0.3});
  return m;
}

PlanRequest request(P2 a, P2 b, std::uint32_t seed) {
  PlanRequest r;
  r.start = a;
  r.goal = b;
  r.bounds = kField;
  r.seed = seed;
  return r;
}

// Distance from p to the nearest obstacle surface (negative inside), closed form for discs.
double wall_clearance(const Polyline& path) {
  double best = 1e9;
  for (std::size_t i = 0; i + 1 < path.size(); ++i)
    for (double y = -4.5; y <= 2.0; y += 0.4)
      best = std::fmin(best, segment_distance({0, y}, path[i], path[i + 1]) - 0.3);
  return best;
}

}  // namespace

TEST(OmplPlanner, FreeStraightLineNeedsNoSearch) {
  ObstacleMap m(0.35);
  m.add(DiscObstacle{{0, 3}, 0.5});
  const PlanResult r = plan_path(m, request({-4, -2}, {4, -2}, 1));
  EXPECT_EQ(r.status, PlanStatus::Straight);
  ASSERT_EQ(r.path.size(), 2u);
  EXPECT_EQ(r.iterations, 0);
}

TEST(OmplPlanner, DetoursThroughTheGapWithClearance) {
  const ObstacleMap m = wall_map();
  const PlanResult r = plan_path(m, request({-3, -2}, {3, -2}, 42));
  ASSERT_EQ(r.status, PlanStatus::Planned) << to_string(r.status);
  ASSERT_GE(r.path.size(), 3u);
  EXPECT_DOUBLE_EQ(r.path.front().x, -3);
  EXPECT_DOUBLE_EQ(r.path.back().x, 3);
  EXPECT_TRUE(m.polyline_free(r.path));
  EXPECT_GE(wall_clearance(r.path), 0.35 - 1e-6);  // the footprint never touches a disc
  // It must cross x = 0 above the wall's top disc (centre y = 1.9), footprint clear of it.
  bool crossed = false;
  for (std::size_t i = 0; i + 1 < r.path.size(); ++i) {
    const P2 a = r.path[i], b = r.path[i + 1];
    if ((a.x < 0) == (b.x < 0)) continue;
    const double y = a.y + (b.y - a.y) * (0 - a.x) / (b.x - a.x);
    EXPECT_GE(y, 1.9 + 0.3 + 0.35 - 1e-6);
    crossed = true;
  }
  EXPECT_TRUE(crossed);
  // Shortcutting leaves no vertex that could be dropped.
  for (std::size_t i = 0; i + 2 < r.path.size(); ++i)
    EXPECT_FALSE(m.segment_free(r.path[i], r.path[i + 2])) << "vertex " << i + 1 << " is redundant";
}

TEST(OmplPlanner, PathAroundADiscIsNearlyTheShortest) {
  ObstacleMap m(0.25);
  m.add(DiscObstacle{{0, 0}, 1.0});
  // Shortest way from (-3, 0) to (3, 0) around a disc of radius R = 1.25 (footprint included):
  // two tangents of sqrt(9 - R^2) and the arc between the tangent points.
  const double R = 1.25, kPi = std::acos(-1.0);
  const double shortest = 2 * std::sqrt(9 - R * R) + R * (kPi - 2 * std::acos(R / 3));
  for (std::uint32_t seed = 1; seed <= 5; ++seed) {
    const PlanResult r = plan_path(m, request({-3, 0}, {3, 0}, seed));
    ASSERT_EQ(r.status, PlanStatus::Planned);
    EXPECT_GE(length(r.path), shortest - 1e-9);
    EXPECT_LT(length(r.path), shortest * 1.05) << "seed " << seed;
  }
}

TEST(OmplPlanner, SameSeedSamePathWhateverRanBefore) {
  const ObstacleMap m = wall_map();
  const PlanResult a = plan_path(m, request({-3, -2}, {3, -2}, 7));
  // Disturb OMPL's process-wide seed generator and run other plans in between.
  for (int i = 0; i < 5; ++i) {
    ompl::RNG rng;
    rng.uniform01();
    plan_path(m, request({-3, -1}, {3, -3}, 100 + i));
  }
  const PlanResult b = plan_path(m, request({-3, -2}, {3, -2}, 7));
  ASSERT_EQ(a.status, PlanStatus::Planned);
  EXPECT_EQ(a.iterations, b.iterations);
  ASSERT_EQ(a.path.size(), b.path.size());
  for (std::size_t i = 0; i < a.path.size(); ++i) {
    EXPECT_EQ(a.path[i].x, b.path[i].x);
    EXPECT_EQ(a.path[i].y, b.path[i].y);
  }
}

TEST(OmplPlanner, SeedsChangeTheSearch) {
  const ObstacleMap m = wall_map();
  int distinct = 0;
  const PlanResult first = plan_path(m, request({-3, -2}, {3, -2}, 1));
  for (std::uint32_t s = 2; s <= 10; ++s) {
    const PlanResult r = plan_path(m, request({-3, -2}, {3, -2}, s));
    ASSERT_EQ(r.status, PlanStatus::Planned);
    if (r.path.size() != first.path.size() || r.path[1].x != first.path[1].x) ++distinct;
  }
  EXPECT_GT(distinct, 0);
}

TEST(OmplPlanner, ReportsBlockedEndsAndGivesUpOnEnclosedGoals) {
  ObstacleMap m(0.25);
  m.add(DiscObstacle{{0, 0}, 0.5});
  EXPECT_EQ(plan_path(m, request({0.2, 0}, {4, 0}, 1)).status, PlanStatus::InvalidStart);
  EXPECT_EQ(plan_path(m, request({4, 0}, {0.2, 0}, 1)).status, PlanStatus::InvalidGoal);

  // A goal inside a closed ring of discs cannot be reached.
  ObstacleMap ring(0.25);
  const double kPi = std::acos(-1.0);
  for (int k = 0; k < 24; ++k)
    ring.add(DiscObstacle{{3 + 1.5 * std::cos(2 * kPi * k / 24), 1.5 * std::sin(2 * kPi * k / 24)}, 0.3});
  PlanRequest r = request({-4, 0}, {3, 0}, 1);
  r.max_iterations = 300;
  const auto t0 = std::chrono::steady_clock::now();
  const PlanResult f = plan_path(ring, r);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(f.status, PlanStatus::Failed);
  EXPECT_EQ(f.iterations, 300);
  EXPECT_TRUE(f.path.empty());
  EXPECT_LT(ms, 2000.0);
}

TEST(OmplPlanner, ShortcutKeepsEndsAndDropsVerticesInSight) {
  ObstacleMap m(0.25);
  const Polyline zig{{0, 0}, {1, 1}, {2, 0}, {3, 1}, {4, 0}};
  const Polyline s = shortcut(m, zig);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s.back().x, 4);
  const Polyline hat{{0, 0}, {1, 1}, {2, 1}, {3, 1}, {4, 0}};
  m.add(DiscObstacle{{2, 0}, 0.3});  // blocks the straight line, not the hat
  const Polyline t = shortcut(m, hat);
  ASSERT_EQ(t.size(), 3u);  // (0,0) sees (3,1) past the disc; (3,1) sees the end
  EXPECT_EQ(t[1].x, 3);
  EXPECT_TRUE(m.polyline_free(t));
}

TEST(OmplPlanner, PlanSeedsAreDistinctAndNonZero) {
  EXPECT_NE(plan_seed(1, 0), plan_seed(1, 1));
  EXPECT_NE(plan_seed(1, 0), plan_seed(2, 0));
  for (std::uint64_t k = 0; k < 1000; ++k) EXPECT_NE(plan_seed(0, k), 0u);
  EXPECT_EQ(plan_seed(5, 9), plan_seed(5, 9));
}
