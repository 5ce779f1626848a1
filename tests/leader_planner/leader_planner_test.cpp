// The leader_planner component through the Harness: when it plans, what it publishes.
#include <gtest/gtest.h>

#include <cmath>

#include "components/leader_planner/leader_planner.h"
#include "framework/core/testing.h"

using namespace cohort;

namespace {

msgs::TeamStates team_at(double x, double y, double t = 0) {
  msgs::TeamStates team;
  for (int id = 1; id <= 3; ++id) {
    msgs::RobotState r;
    r.id = id;
    r.pose = {id == 2 ? x : 0.0, id == 2 ? y : 3.0 * id - 6, 0};
    r.stamp = t;
    team.robots.push_back(r);
  }
  return team;
}

msgs::Mode mode(msgs::FormationMode m, int leader) {
  msgs::Mode x;
  x.robot_id = 2;
  x.formation = m;
  x.leader_id = leader;
  return x;
}

double min_clearance(const msgs::Path& p, double cx, double cy, double r) {
  double best = 1e9;
  for (std::uint32_t i = 0; i + 1 < p.points.size(); ++i) {
    const double ax = p.points[i].x, ay = p.points[i].y;
    const double dx = p.points[i + 1].x - ax, dy = p.points[i + 1].y - ay;
    const double l2 = dx * dx + dy * dy;
    double t = l2 > 0 ? ((cx - ax) * dx + (cy - ay) * dy) / l2 : 0;
    t = std::fmin(1, std::fmax(0, t));
    best = std::fmin(best, std::hypot(ax + t * dx - cx, ay + t * dy - cy) - r);
  }
  return best;
}

}  // namespace

TEST(LeaderPlannerComponent, PlansOnlyWhileThisRobotLeadsASearch) {
  auto h = Harness::of<LeaderPlanner>({{"id", std::int64_t{2}}});
  h.set("team", team_at(4.3, -3.1));
  h.set("mode", mode(msgs::FormationMode::Track, 2));
  h.step(0.0);
  EXPECT_EQ(h.out<msgs::Path>("path"), nullptr);
  h.set("mode", mode(msgs::FormationMode::Follow, 1));  // someone else leads
  h.step();
  EXPECT_EQ(h.out<msgs::Path>("path"), nullptr);
  EXPECT_EQ(h.out<msgs::Waypoint>("waypoint"), nullptr);

  h.set("mode", mode(msgs::FormationMode::Follow, 2));
  h.step();
  const msgs::Path* p = h.out<msgs::Path>("path");
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(p->robot_id, 2);
  EXPECT_EQ(p->revision, 1u);
  ASSERT_EQ(p->points.size(), 3u);
  EXPECT_DOUBLE_EQ(p->points[0].x, 4.3);
  EXPECT_DOUBLE_EQ(p->points[1].x, 4.2);  // nearest lane end of the default field, inset 1.8 m
  EXPECT_DOUBLE_EQ(p->points[1].y, -2.2);
  const msgs::Waypoint* w = h.out<msgs::Waypoint>("waypoint");
  ASSERT_NE(w, nullptr);
  EXPECT_EQ(w->index, 0);
  EXPECT_EQ(w->count, 6);
  // Unchanged inputs: the path is not republished, the waypoint is.
  h.step();
  EXPECT_EQ(h.writes("path"), 1u);
  EXPECT_EQ(h.writes("waypoint"), 2u);
}

TEST(LeaderPlannerComponent, AvoidsObstaclesFromItsInputAndParameters) {
  auto h = Harness::of<LeaderPlanner>({{"id", std::int64_t{2}},
                                       {"static_boxes", Table{{-2.0, 0.0, 1.6, 0.8, 0.0}}},
                                       {"footprint", 0.25},
                                       {"clearance", 0.15}});
  msgs::Obstacles obs;
  obs.discs.push_back({{0.0, -2.2}, 0.5});
  h.set("obstacles", obs);
  h.set("team", team_at(4.3, -3.1));
  h.set("mode", mode(msgs::FormationMode::Follow, 2));
  h.step(0.0);
  const msgs::Path* p = h.out<msgs::Path>("path");
  ASSERT_NE(p, nullptr);
  EXPECT_GT(p->points.size(), 3u);  // a detour around the disc
  EXPECT_GE(min_clearance(*p, 0.0, -2.2, 0.5), 0.4 - 1e-6);
  EXPECT_DOUBLE_EQ(p->points[p->points.size() - 1].x, -4.2);
}

TEST(LeaderPlannerComponent, AvoidsBoxesFromThePlant) {
  auto h = Harness::of<LeaderPlanner>({{"id", std::int64_t{2}}});
  msgs::Boxes boxes;
  msgs::Box b;
  b.center = {2.0, -2.2};
  b.size_x = 0.6;
  b.size_y = 1.0;
  boxes.items.push_back(b);
  h.set("boxes", boxes);
  h.set("team", team_at(4.3, -3.1));
  h.set("mode", mode(msgs::FormationMode::Follow, 2));
  h.step(0.0);
  const msgs::Path* p = h.out<msgs::Path>("path");
  ASSERT_NE(p, nullptr);
  // Sample the path densely: every point keeps footprint + clearance (0.4 m) from the box.
  double closest = 1e9;
  for (std::uint32_t i = 0; i + 1 < p->points.size(); ++i)
    for (int k = 0; k <= 1000; ++k) {
      const double x = p->points[i].x + (p->points[i + 1].x - p->points[i].x) * k / 1000.0;
      const double y = p->points[i].y + (p->points[i + 1].y - p->points[i].y) * k / 1000.0;
      const double u = std::fmax(std::fabs(x - 2.0) - 0.3, 0.0), v = std::fmax(std::fabs(y + 2.2) - 0.5, 0.0);
      closest = std::fmin(closest, std::hypot(u, v));
    }
  EXPECT_GE(closest, 0.4 - 1e-3);
  EXPECT_GT(p->points.size(), 3u);
}

// Closest distance of a path, sampled densely, to the walls of the field [-6, 6] x [-4, 4] [m].
double wall_clearance(const msgs::Path& p) {
  double closest = 1e9;
  for (std::uint32_t i = 0; i + 1 < p.points.size(); ++i)
    for (int k = 0; k <= 1000; ++k) {
      const double x = p.points[i].x + (p.points[i + 1].x - p.points[i].x) * k / 1000.0;
      const double y = p.points[i].y + (p.points[i + 1].y - p.points[i].y) * k / 1000.0;
      closest = std::fmin(closest, std::fmin(std::fmin(6 - x, x + 6), std::fmin(4 - y, y + 4)));
    }
  return closest;
}

// A disc 0.65 m off the south wall blocks the way from (2, -3.3) to the first lane end (4.2, -2.2).
// The area's edge is no boundary here (bounds_margin 3 m): without `walls` some seeds take the
// way between disc and wall, nearer than the footprint (0.4 m) to it; with the field's walls no
// seed does, and the detour keeps 0.4 m off the disc as well.
TEST(LeaderPlannerComponent, PathsRoundAnObstacleNearAWallKeepOffTheWall) {
  msgs::Obstacles obs;
  obs.discs.push_back({{3.1, -2.75}, 0.6});
  int near_without = 0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    for (const bool walls : {false, true}) {
      ParamValues params{{"id", std::int64_t{2}}, {"bounds_margin", 3.0}};
      if (walls) params.emplace("walls", std::vector<double>{-6, -4, 6, 4});
      auto h = Harness::of<LeaderPlanner>(params, seed);
      h.set("obstacles", obs);
      h.set("team", team_at(2.0, -3.3));
      h.set("mode", mode(msgs::FormationMode::Follow, 2));
      h.step(0.0);
      const msgs::Path* p = h.out<msgs::Path>("path");
      ASSERT_NE(p, nullptr) << "seed " << seed;
      ASSERT_GT(p->points.size(), 2u);
      EXPECT_DOUBLE_EQ(p->points[p->points.size() - 1].x, -4.2);  // the lane ends behind it
      EXPECT_GE(min_clearance(*p, 3.1, -2.75, 0.6), 0.4 - 1e-6) << "seed " << seed;
      if (walls)
        EXPECT_GE(wall_clearance(*p), 0.4 - 1e-3) << "seed " << seed;
      else
        near_without += wall_clearance(*p) < 0.4 - 1e-3;
    }
  }
  EXPECT_GE(near_without, 1) << "no seed went between disc and wall: the test shows nothing";
}

// Lanes with no inset (margin 0) lie on the walls: with `walls` their points move off them, to
// the nearest point the footprint (0.4 m) leaves free, and every path keeps 0.4 m off.
TEST(LeaderPlannerComponent, LawnmowerPointsOnTheWallsMoveOff) {
  auto h = Harness::of<LeaderPlanner>({{"id", std::int64_t{2}},
                                       {"margin", std::vector<double>{0.0, 0.0}},
                                       {"walls", std::vector<double>{-6, -4, 6, 4}}});
  h.set("team", team_at(4.3, -3.1));
  h.set("mode", mode(msgs::FormationMode::Follow, 2));
  h.step(0.0);
  const msgs::Path* p = h.out<msgs::Path>("path");
  ASSERT_NE(p, nullptr);
  ASSERT_GE(p->points.size(), 2u);
  // The first lane end, the corner (6, -4), moved to the ring of 0.6 m at 135 degrees.
  EXPECT_NEAR(p->points[1].x, 6.0 - 0.6 * std::sqrt(0.5), 1e-9);
  EXPECT_NEAR(p->points[1].y, -4.0 + 0.6 * std::sqrt(0.5), 1e-9);
  EXPECT_GE(wall_clearance(*p), 0.4 - 1e-3);
}

// A leader handed the lead at 1.5 m/s toward the south wall first runs on straight to where it
// can stop at brake_accel = 2 m/s^2 (0.5625 m on), and no further than 0.4 m off the wall.
TEST(LeaderPlannerComponent, ANewSearchStartsWithTheStopBeforeTheFirstTurn) {
  for (const double y0 : {-2.6, -3.2}) {
    auto h =
        Harness::of<LeaderPlanner>({{"id", std::int64_t{2}}, {"walls", std::vector<double>{-6, -4, 6, 4}}});
    msgs::TeamStates team = team_at(1.0, y0);
    team.robots[1].velocity = {0.0, -1.5, 0.0};
    h.set("team", team);
    h.set("mode", mode(msgs::FormationMode::Follow, 2));
    h.step(0.0);
    const msgs::Path* p = h.out<msgs::Path>("path");
    ASSERT_NE(p, nullptr);
    ASSERT_GE(p->points.size(), 3u);
    EXPECT_DOUBLE_EQ(p->points[1].x, 1.0);
    if (y0 == -2.6) {
      EXPECT_NEAR(p->points[1].y, -2.6 - 0.5625, 1e-12);
    } else {  // -3.7625 would be 0.24 m from the wall: as far as is free
      EXPECT_GE(p->points[1].y, -3.6);
      EXPECT_LT(p->points[1].y, -3.59);
    }
    EXPECT_GE(wall_clearance(*p), 0.4 - 1e-3);
  }
}

TEST(LeaderPlannerComponent, PlansAroundAMateThatFellSilent) {
  auto h = Harness::of<LeaderPlanner>({{"id", std::int64_t{2}}});
  // Robot 1 stands on the first lane (y = -2.2) and stops publishing at t = 0.
  auto team = [](double t) {
    msgs::TeamStates s = team_at(4.3, -3.1, t);
    for (auto& r : s.robots)
      if (r.id == 1) r.pose = {1.0, -2.2, 0}, r.stamp = 0;
    return s;
  };
  h.set("mode", mode(msgs::FormationMode::Follow, 2));
  h.set("team", team(0.0));
  h.step(0.0);
  const msgs::Path* p = h.out<msgs::Path>("path");
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(p->points.size(), 3u);  // still live: the straight lane
  for (int k = 1; k <= 12; ++k) {
    h.set("team", team(0.05 * k));
    h.step(0.05 * k);
  }
  p = h.out<msgs::Path>("path");
  EXPECT_GT(p->revision, 1u);
  // Silent for 0.5 s: a disc of the robot's radius, kept clear by footprint + clearance.
  EXPECT_GE(min_clearance(*p, 1.0, -2.2, 0.25), 0.4 - 1e-6);
}

TEST(LeaderPlannerComponent, ANewLeadStartsAFreshSearchAndTheAreaInputReplacesTheParameter) {
  auto h = Harness::of<LeaderPlanner>({{"id", std::int64_t{2}}});
  h.set("team", team_at(4.3, -3.1));
  h.set("mode", mode(msgs::FormationMode::Follow, 2));
  h.step(0.0);
  h.set("mode", mode(msgs::FormationMode::Track, 2));
  h.step();
  h.set("team", team_at(-5.0, 3.5));
  h.set("mode", mode(msgs::FormationMode::Follow, 2));
  h.step();
  const msgs::Path* p = h.out<msgs::Path>("path");
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(p->revision, 2u);
  EXPECT_DOUBLE_EQ(p->points[1].x, -4.2);  // the corner nearest to the robot now
  EXPECT_DOUBLE_EQ(p->points[1].y, 2.2);

  msgs::SearchArea a;
  a.min = {-2, -2};
  a.max = {2, 2};
  h.set("area", a);
  h.step();
  p = h.out<msgs::Path>("path");
  EXPECT_EQ(p->revision, 3u);
  for (std::uint32_t i = 1; i < p->points.size(); ++i) EXPECT_LE(std::fabs(p->points[i].x), 2.0);
}

TEST(LeaderPlannerComponent, SameSeedSamePaths) {
  auto run = [](std::uint64_t seed) {
    auto h = Harness::of<LeaderPlanner>({{"id", std::int64_t{2}}}, seed);
    msgs::Obstacles obs;
    obs.discs.push_back({{0.0, -2.2}, 0.5});
    h.set("obstacles", obs);
    h.set("team", team_at(4.3, -3.1));
    h.set("mode", mode(msgs::FormationMode::Follow, 2));
    h.step(0.0);
    std::vector<double> xs;
    for (const auto& q : h.out<msgs::Path>("path")->points) xs.push_back(q.x), xs.push_back(q.y);
    return xs;
  };
  EXPECT_EQ(run(3), run(3));
}

TEST(LeaderPlannerComponent, RejectsBadParameters) {
  EXPECT_THROW(
      Harness::of<LeaderPlanner>({{"id", std::int64_t{2}}, {"area", std::vector<double>{1, 0, 0, 1}}}),
      std::invalid_argument);
  EXPECT_THROW(Harness::of<LeaderPlanner>({{"id", std::int64_t{2}}, {"area", std::vector<double>{1, 2}}}),
               std::invalid_argument);
  EXPECT_THROW(
      Harness::of<LeaderPlanner>({{"id", std::int64_t{2}}, {"static_boxes", Table{{0, 0, -1, 1, 0}}}}),
      std::invalid_argument);
  EXPECT_THROW(
      Harness::of<LeaderPlanner>({{"id", std::int64_t{2}}, {"walls", std::vector<double>{6, -4, -6, 4}}}),
      std::invalid_argument);
  EXPECT_THROW(Harness::of<LeaderPlanner>({{"id", std::int64_t{2}}, {"pattern", std::string("spiral")}}),
               std::invalid_argument);
}

TEST(LeaderPlannerComponent, WarnsWithoutItsOwnState) {
  auto h = Harness::of<LeaderPlanner>({{"id", std::int64_t{7}}});
  h.set("team", team_at(0, 0));
  h.set("mode", mode(msgs::FormationMode::Follow, 7));
  h.step(0.0);
  EXPECT_EQ(h.out<msgs::Path>("path"), nullptr);
  EXPECT_EQ(h.warnings("leader_planner: own state missing from team"), 1u);
}

// An obstacle with a NaN radius from the wire is left out with a warning; the plan is the same
// as without it.
TEST(LeaderPlannerComponent, IgnoresANonFiniteObstacleWithAWarning) {
  auto h = Harness::of<LeaderPlanner>({{"id", std::int64_t{2}}});
  h.set("team", team_at(4.3, -3.1));
  h.set("mode", mode(msgs::FormationMode::Follow, 2));
  msgs::Obstacles o;
  o.discs.push_back({{0.0, 0.0}, std::nan("")});
  h.set("obstacles", o);
  h.step(0.0);
  EXPECT_EQ(h.warnings("leader_planner: an obstacle with a non-finite value or a negative size was ignored"),
            1u);
  const msgs::Path* p = h.out<msgs::Path>("path");
  ASSERT_NE(p, nullptr);
  ASSERT_EQ(p->points.size(), 3u);
  EXPECT_DOUBLE_EQ(p->points[1].x, 4.2);
  EXPECT_DOUBLE_EQ(p->points[1].y, -2.2);
}
