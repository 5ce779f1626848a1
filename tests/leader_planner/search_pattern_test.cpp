// Lawnmower layout: lanes, order, start corner and coverage.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "components/leader_planner/search_pattern.h"

using namespace cohort::planner;

namespace {
void expect_point(P2 p, double x, double y) {
  EXPECT_NEAR(p.x, x, 1e-12);
  EXPECT_NEAR(p.y, y, 1e-12);
}
}  // namespace

TEST(Lawnmower, DefaultFieldHasThreeLanesFromTheNearestCorner) {
  LawnmowerSpec spec;
  spec.area = {{-6, -4}, {6, 4}};
  // Inset to x in [-4.8, 4.8], y in [-2.8, 2.8]; 5.6 m across at most 3 m apart -> 3 lanes.
  const Polyline p = lawnmower(spec, {4.3, -3.1});  // the paper's leader start (Sim 3)
  ASSERT_EQ(p.size(), 6u);
  expect_point(p[0], 4.8, -2.8);
  expect_point(p[1], -4.8, -2.8);
  expect_point(p[2], -4.8, 0.0);
  expect_point(p[3], 4.8, 0.0);
  expect_point(p[4], 4.8, 2.8);
  expect_point(p[5], -4.8, 2.8);
  EXPECT_NEAR(length(p), 3 * 9.6 + 5.6, 1e-9);
  EXPECT_NEAR(lawnmower_length(spec), 3 * 9.6 + 5.6, 1e-9);
}

TEST(Lawnmower, PaperSim3PathIsATwoLanePattern) {
  // Sim 3: the leader turns at (-4.3, -3), (-4.5, 3) and (4.5, 3).
  LawnmowerSpec spec;
  spec.area = {{-6, -4}, {6, 4}};
  spec.margin = {1.5, 1.0};
  spec.spacing = 6.0;
  const Polyline p = lawnmower(spec, {4.3, -3.1});
  ASSERT_EQ(p.size(), 4u);
  expect_point(p[0], 4.5, -3);
  expect_point(p[1], -4.5, -3);
  expect_point(p[2], -4.5, 3);
  expect_point(p[3], 4.5, 3);
}

TEST(Lawnmower, StartsAtWhicheverCornerIsNearest) {
  LawnmowerSpec spec;
  spec.area = {{-6, -4}, {6, 4}};
  expect_point(lawnmower(spec, {-5, 3.9})[0], -4.8, 2.8);
  expect_point(lawnmower(spec, {5, 3.9})[0], 4.8, 2.8);
  expect_point(lawnmower(spec, {-5, -3.9})[0], -4.8, -2.8);
  const Polyline p = lawnmower(spec, {-5, 3.9});
  expect_point(p[1], 4.8, 2.8);
  expect_point(p.back(), 4.8, -2.8);  // three lanes end on the far side
}

TEST(Lawnmower, LanesRunAlongTheLongerSide) {
  LawnmowerSpec spec;
  spec.area = {{0, 0}, {4, 10}};
  spec.margin = {0.5, 0.5};
  spec.spacing = 1.5;
  const Polyline p = lawnmower(spec, {0, 0});
  // Inset x in [0.5, 3.5]: 3 m across at most 1.5 m apart -> 3 lanes along y.
  ASSERT_EQ(p.size(), 6u);
  expect_point(p[0], 0.5, 0.5);
  expect_point(p[1], 0.5, 9.5);
  expect_point(p[2], 2.0, 9.5);
  expect_point(p[5], 3.5, 9.5);
}

TEST(Lawnmower, AlternatePassesRunAlongTheShorterSide) {
  LawnmowerSpec spec;
  spec.area = {{-6, -4}, {6, 4}};
  spec.along_longer = false;
  // Inset x in [-4.8, 4.8]: 9.6 m across at most 3 m apart -> 5 lanes 2.4 m apart, along y.
  const Polyline p = lawnmower(spec, {-4.8, 2.8});  // where the first pass ended
  ASSERT_EQ(p.size(), 10u);
  expect_point(p[0], -4.8, 2.8);
  expect_point(p[1], -4.8, -2.8);
  expect_point(p[2], -2.4, -2.8);
  expect_point(p[9], 4.8, -2.8);
  EXPECT_NEAR(length(p), 5 * 5.6 + 9.6, 1e-9);
}

TEST(Lawnmower, EveryPointOfTheInsetAreaIsWithinHalfASpacingOfALane) {
  std::mt19937 gen(3);
  for (double spacing : {0.7, 1.3, 2.0, 3.0, 5.0}) {
    LawnmowerSpec spec;
    spec.area = {{-6, -4}, {6, 4}};
    spec.spacing = spacing;
    const Polyline p = lawnmower(spec, {0, 0});
    std::uniform_real_distribution<double> ux(-4.8, 4.8), uy(-2.8, 2.8);
    for (int i = 0; i < 500; ++i) {
      const P2 q{ux(gen), uy(gen)};
      double best = 1e9;
      for (std::size_t k = 0; k + 1 < p.size(); ++k)
        best = std::fmin(best, segment_distance(q, p[k], p[k + 1]));
      EXPECT_LE(best, spacing / 2 + 1e-9) << "spacing " << spacing;
    }
  }
}

TEST(Lawnmower, ThinAreaCollapsesToItsCentreLine) {
  LawnmowerSpec spec;
  spec.area = {{-6, -0.5}, {6, 0.5}};
  const Polyline p = lawnmower(spec, {-6, 0});
  ASSERT_EQ(p.size(), 2u);
  expect_point(p[0], -4.8, 0);
  expect_point(p[1], 4.8, 0);
}
