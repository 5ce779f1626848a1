// ObstacleMap: libccd answers against closed-form planar distances.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "components/leader_planner/obstacle_map.h"

using namespace cohort::planner;

namespace {

// Distance from p to a rotated rectangle (0 inside), computed in the box frame.
double box_distance(P2 p, const BoxObstacle& b) {
  const double c = std::cos(b.yaw), s = std::sin(b.yaw);
  const P2 d = p - b.center;
  const double u = std::fabs(c * d.x + s * d.y) - b.half_x;
  const double v = std::fabs(-s * d.x + c * d.y) - b.half_y;
  return std::hypot(std::fmax(u, 0.0), std::fmax(v, 0.0));
}

}  // namespace

TEST(ObstacleMap, DiscAgainstFootprintAtContactDistance) {
  ObstacleMap m(0.25);
  m.add(DiscObstacle{{0, 0}, 0.5});
  EXPECT_FALSE(m.point_free({0.74, 0}));
  EXPECT_TRUE(m.point_free({0.76, 0}));
  EXPECT_FALSE(m.point_free({0.5, 0.5}));   // 0.707 < 0.75
  EXPECT_TRUE(m.point_free({0.54, 0.54}));  // 0.764 > 0.75
}

TEST(ObstacleMap, SweptSegmentCatchesAnObstacleBetweenFreeEnds) {
  ObstacleMap m(0.25);
  m.add(DiscObstacle{{0, 0}, 0.5});
  // Both ends are far from the disc; only the middle of the motion passes it.
  EXPECT_TRUE(m.point_free({-2, 0.7}));
  EXPECT_TRUE(m.point_free({2, 0.7}));
  EXPECT_FALSE(m.segment_free({-2, 0.7}, {2, 0.7}));  // passes 0.70 from the centre < 0.75
  EXPECT_TRUE(m.segment_free({-2, 0.8}, {2, 0.8}));   // 0.80 > 0.75
}

TEST(ObstacleMap, BoxCornersAreRoundedByTheFootprint) {
  ObstacleMap m(0.25);
  m.add(BoxObstacle{{0, 0}, 1.0, 0.5, 0.0});
  EXPECT_FALSE(m.point_free({1.2, 0}));
  EXPECT_TRUE(m.point_free({1.3, 0}));
  EXPECT_TRUE(m.point_free({1.2, 0.7}));     // 0.283 from the corner
  EXPECT_FALSE(m.point_free({1.15, 0.65}));  // 0.212 from the corner
  ObstacleMap r(0.25);
  r.add(BoxObstacle{{0, 0}, 1.0, 0.5, std::acos(-1.0) / 2});  // long side now along y
  EXPECT_FALSE(r.point_free({0, 1.2}));
  EXPECT_TRUE(r.point_free({1.2, 0}));
}

TEST(ObstacleMap, AgreesWithClosedFormOnRandomQueries) {
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> pos(-3, 3), rad(0.1, 1.0), ang(-3.2, 3.2);
  int checked = 0;
  for (int i = 0; i < 3000; ++i) {
    const double fp = 0.25;
    const DiscObstacle d{{pos(gen), pos(gen)}, rad(gen)};
    const BoxObstacle b{{pos(gen), pos(gen)}, rad(gen), rad(gen), ang(gen)};
    const P2 a{pos(gen), pos(gen)}, e{pos(gen), pos(gen)};
    ObstacleMap md(fp), mb(fp);
    md.add(d);
    mb.add(b);
    // Disc against the swept footprint: distance from the centre to the segment.
    const double gap_d = segment_distance(d.center, a, e) - (fp + d.radius);
    if (std::fabs(gap_d) > 1e-6) {
      EXPECT_EQ(md.segment_free(a, e), gap_d > 0) << "disc " << i;
      ++checked;
    }
    const double gap_b = box_distance(a, b) - fp;
    if (std::fabs(gap_b) > 1e-6) {
      EXPECT_EQ(mb.point_free(a), gap_b > 0) << "box " << i;
      ++checked;
    }
  }
  EXPECT_GT(checked, 5900);
}

TEST(ObstacleMap, SweptBoxCheckMatchesDenseSampling) {
  // A segment is blocked by a box exactly when some point along it is: sample finely.
  std::mt19937 gen(11);
  std::uniform_real_distribution<double> pos(-3, 3), rad(0.1, 1.0), ang(-3.2, 3.2);
  for (int i = 0; i < 400; ++i) {
    const BoxObstacle b{{pos(gen), pos(gen)}, rad(gen), rad(gen), ang(gen)};
    const P2 a{pos(gen), pos(gen)}, e{pos(gen), pos(gen)};
    double closest = 1e9;
    for (int k = 0; k <= 4000; ++k) closest = std::fmin(closest, box_distance(a + (k / 4000.0) * (e - a), b));
    if (std::fabs(closest - 0.25) < 2e-3) continue;  // too close to call with sampling
    ObstacleMap m(0.25);
    m.add(b);
    EXPECT_EQ(m.segment_free(a, e), closest > 0.25) << i;
  }
}

TEST(ObstacleMap, NearestFreePointLeavesTheObstacle) {
  ObstacleMap m(0.25);
  m.add(DiscObstacle{{1, 1}, 0.5});
  P2 q;
  ASSERT_TRUE(m.nearest_free({1.1, 1.0}, 0.05, 2.0, q));
  EXPECT_TRUE(m.point_free(q));
  EXPECT_LT(dist(q, {1.1, 1.0}), 0.75 + 0.05);             // first free ring: just outside contact
  EXPECT_FALSE(m.nearest_free({1.1, 1.0}, 0.05, 0.3, q));  // not within 0.3 m
}

TEST(ObstacleMap, FarObstaclesSkipTheNarrowPhase) {
  ObstacleMap m(0.25);
  for (int i = 0; i < 10; ++i) m.add(DiscObstacle{{10.0 + i, 10.0}, 0.3});
  EXPECT_TRUE(m.segment_free({0, 0}, {1, 1}));
  EXPECT_EQ(m.narrow_checks(), 0u);
}

// The field's walls as boxes: the footprint (0.4 m) keeps 0.4 m off every edge, corners closed.
TEST(ObstacleMap, WallBoxesKeepTheFootprintInsideTheField) {
  ObstacleMap map(0.4);
  for (const auto& w : wall_boxes({{-6, -4}, {6, 4}})) map.add(w);
  EXPECT_TRUE(map.point_free({0, -3.59}));
  EXPECT_FALSE(map.point_free({0, -3.61}));
  EXPECT_TRUE(map.point_free({5.59, 0}));
  EXPECT_FALSE(map.point_free({5.61, 0}));
  EXPECT_FALSE(map.point_free({-5.7, 3.7}));
  EXPECT_FALSE(map.segment_free({0, -3.0}, {2, -3.7}));  // a straight run into the wall
  EXPECT_TRUE(map.segment_free({-5.5, -3.5}, {5.5, 3.5}));
}
