// Formation metrics against hand-computed geometry.
#include "components/metrics/formation_metrics.h"

#include <gtest/gtest.h>

#include <cmath>

namespace cohort::metrics {
namespace {

const double kPi = std::acos(-1.0);

Pose around(double angle, double d, double heading_offset = 0) {
  // A robot d from the origin at `angle`, facing the origin (plus an offset).
  return {d * std::cos(angle), d * std::sin(angle), angle + kPi + heading_offset};
}

TEST(Metrics, DistanceAndFacing) {
  EXPECT_DOUBLE_EQ(distance({3, 4, 0}, {0, 0}), 5.0);
  EXPECT_NEAR(facing_error({0, 0, 0}, {1, 1}), kPi / 4, 1e-15);
  EXPECT_NEAR(facing_error({0, 0, 3 * kPi / 4}, {1, 1}), -kPi / 2, 1e-15);
  // Wraps into (-pi, pi]: heading -170 deg, target at +170 deg is 20 deg to the right.
  const double d =
      facing_error({0, 0, -170 * kPi / 180}, {std::cos(170 * kPi / 180), std::sin(170 * kPi / 180)});
  EXPECT_NEAR(d, -20 * kPi / 180, 1e-12);
  EXPECT_NEAR(facing_error(around(1.0, 1.2), {0, 0}), 0.0, 1e-12);
}

TEST(Metrics, InnerProductOfEq18d) {
  const Point ball{0, 0};
  EXPECT_NEAR(inner_product({-1, 0, 0}, ball, {1, 0}), 1.0, 1e-15);  // behind the moving ball
  EXPECT_NEAR(inner_product({1, 0, 0}, ball, {1, 0}), -1.0, 1e-15);  // in front of it
  EXPECT_NEAR(inner_product({0, -1, 0}, ball, {1, 0}), 0.0, 1e-15);  // beside it
  EXPECT_NEAR(inner_product({-1, -1, 0}, ball, {2, 0}), std::sqrt(0.5), 1e-15);
  EXPECT_DOUBLE_EQ(inner_product({-1, 0, 0}, ball, {0.01, 0}), 0.0);  // still: inactive
}

TEST(Metrics, ObservationCovarianceIsEq17Rotated) {
  const Cov c = observation_covariance({0, -2, 0}, {0, 0}, 0.01, 0.0012);  // line of sight along +y
  EXPECT_NEAR(c.yy, 0.01 * 4, 1e-15);
  EXPECT_NEAR(c.xx, 0.0012 * 2, 1e-15);
  EXPECT_NEAR(c.xy, 0.0, 1e-15);
  const Cov d = observation_covariance(around(0.7, 2.0), {0, 0}, 0.01, 0.0012);
  EXPECT_NEAR(d.det(), 0.04 * 0.0024, 1e-15);
}

TEST(Metrics, MergedCovarianceOfASymmetricFormation) {
  // Three robots 120 degrees apart at d: the information sums to 3/2 (1/a + 1/c) I with
  // a = K1 d^2 and c = K2 d, so Sigma_Merged = 2 / (3 (1/a + 1/c)) I.
  const double k1 = 0.01, k2 = 0.0012, d = 1.2;
  const double a = k1 * d * d, c = k2 * d;
  const double m = 2.0 / (3.0 * (1 / a + 1 / c));
  const std::vector<Pose> spread = {around(0.3, d), around(0.3 + 2 * kPi / 3, d),
                                    around(0.3 + 4 * kPi / 3, d)};
  const Cov merged = merged_covariance(spread, {0, 0}, k1, k2);
  EXPECT_NEAR(merged.xx, m, 1e-12);
  EXPECT_NEAR(merged.yy, m, 1e-12);
  EXPECT_NEAR(merged.xy, 0.0, 1e-12);
  EXPECT_NEAR(merged.det(), m * m, 1e-15);
  // Bunched on one side, the same three robots see the target less well.
  const std::vector<Pose> bunched = {around(0.0, d), around(0.3, d), around(0.6, d)};
  EXPECT_GT(merged_covariance(bunched, {0, 0}, k1, k2).det(), merged.det());
  EXPECT_DOUBLE_EQ(merged_covariance({}, {0, 0}, k1, k2).det(), 0.0);
}

TEST(Metrics, PairsAndGaps) {
  const std::vector<Pose> r = {{0, 0, 0}, {3, 0, 0}, {0, 1.5, 0}};
  EXPECT_DOUBLE_EQ(min_pairwise_distance(r), 1.5);
  EXPECT_TRUE(std::isinf(min_pairwise_distance({{0, 0, 0}})));
  const std::vector<Pose> three = {around(0, 1), around(kPi / 2, 1), around(kPi, 1)};
  const auto g = angular_gaps(three, {0, 0});
  ASSERT_EQ(g.size(), 3u);
  double sum = 0;
  for (double x : g) sum += x;
  EXPECT_NEAR(sum, 2 * kPi, 1e-12);
  EXPECT_NEAR(smallest_gap(three, {0, 0}), kPi / 2, 1e-12);
  const std::vector<Pose> even = {around(1, 1), around(1 + 2 * kPi / 3, 1), around(1 - 2 * kPi / 3, 1)};
  EXPECT_NEAR(smallest_gap(even, {0, 0}), 2 * kPi / 3, 1e-12);
}

TEST(Series, RangeValueAndConvergence) {
  Series s;
  const double v[] = {3.0, 2.0, 1.25, 1.15, 1.2, 1.22};
  for (int i = 0; i < 6; ++i) s.add(i * 0.5, v[i]);
  EXPECT_DOUBLE_EQ(*convergence_time(s, 1.2, 0.1), 1.0);
  EXPECT_FALSE(convergence_time(s, 1.2, 0.01));
  EXPECT_DOUBLE_EQ(*value_at(s, 0.7), 2.0);
  EXPECT_FALSE(value_at(s, -0.1));
  const auto r = range(s, 0.9, 2.5);
  ASSERT_TRUE(r);
  EXPECT_DOUBLE_EQ(r->min, 1.15);
  EXPECT_DOUBLE_EQ(r->max, 1.25);
  EXPECT_FALSE(range(s, 10, 11));
  s.add(3.0, 2.0);  // leaves the band at the end: not converged
  EXPECT_FALSE(convergence_time(s, 1.2, 0.1));
}

TEST(Run, EvaluateAndSummarizeAConvergingTeam) {
  // Three robots approach the ball along straight lines at 0.5 m/s from 3.2 m, facing it, and
  // stop at 1.2 m (t = 4 s): within 0.1 m from t = 3.8 s.
  std::vector<Frame> frames;
  for (int k = 0; k <= 100; ++k) {
    Frame f;
    f.t = 0.1 * k;
    const double d = std::max(1.2, 3.2 - 0.5 * f.t);
    for (int i = 0; i < 3; ++i) f.robots.push_back({i + 1, around(i * 2 * kPi / 3, d)});
    frames.push_back(f);
  }
  Settings s;
  const TeamSeries ts = evaluate(frames, s);
  ASSERT_EQ(ts.robots.size(), 3u);
  EXPECT_EQ(ts.robots[2].id, 3);
  EXPECT_EQ(ts.merged_det.size(), 101u);
  const Summary sum = summarize(ts, s);
  for (const auto& r : sum.robots) {
    EXPECT_NEAR(r.final_distance, 1.2, 1e-12);
    EXPECT_NEAR(r.final_facing_error, 0.0, 1e-12);
    ASSERT_TRUE(r.convergence_time);
    EXPECT_NEAR(*r.convergence_time, 3.8, 0.1 + 1e-9);
  }
  ASSERT_TRUE(sum.team_convergence_time);
  EXPECT_LT(sum.final_merged_det, sum.initial_merged_det);
  EXPECT_NEAR(sum.final_smallest_gap, 2 * kPi / 3, 1e-9);
  EXPECT_NEAR(sum.min_pair_distance, 1.2 * std::sqrt(3.0), 1e-9);
}

TEST(Run, FramesWithoutATargetOnlyCountPairs) {
  Frame f;
  f.target_present = false;
  f.robots = {{1, {0, 0, 0}}, {2, {1, 0, 0}}};
  const TeamSeries ts = evaluate({f}, Settings{});
  EXPECT_TRUE(ts.robots.empty());
  EXPECT_TRUE(ts.merged_det.empty());
  EXPECT_EQ(ts.min_pair_distance.size(), 1u);
  EXPECT_FALSE(summarize(ts, Settings{}).team_convergence_time);
}

TEST(Collisions, CountedByKind) {
  const CollisionCount c =
      count_collisions({{2.0, 1, 2}, {1.0, 3, 0}, {3.0, 2, -1}, {4.0, 0, -2}, {5.0, -1, 1}});
  EXPECT_EQ(c.total, 5u);
  EXPECT_EQ(c.robot_robot, 1u);
  EXPECT_EQ(c.robot_ball, 1u);
  EXPECT_EQ(c.robot_obstacle, 2u);
  EXPECT_EQ(c.ball_obstacle, 1u);
  EXPECT_DOUBLE_EQ(*c.first, 1.0);
  EXPECT_FALSE(count_collisions({}).first);
}

TEST(Teams, WorstGapErrorAgainstAnEvenSpread) {
  EXPECT_EQ(worst_gap_error({around(0, 1.2)}, {0, 0}), 0.0);
  // Four robots at 0, 90, 180 and 250 degrees: gaps 90, 90, 70, 110 against 90.
  const double d = kPi / 180;
  EXPECT_NEAR(
      worst_gap_error({around(0, 1.2), around(90 * d, 1), around(180 * d, 2), around(250 * d, 1.2)}, {0, 0}),
      20 * d, 1e-12);
  EXPECT_NEAR(worst_gap_error({around(0, 1.2), around(120 * d, 1.2), around(240 * d, 1.2)}, {0, 0}), 0,
              1e-12);
}

TEST(Teams, MeanSpeedOverAWindow) {
  // Robot 1 moves 0.1 m per 0.1 s frame (1 m/s), robot 2 stands still: 0.5 m/s on average.
  std::vector<Frame> frames;
  for (int k = 0; k <= 10; ++k) {
    Frame f;
    f.t = 0.1 * k;
    f.robots = {{1, {0.1 * k, 0, 0}}, {2, {3, 3, 0}}};
    frames.push_back(f);
  }
  EXPECT_NEAR(mean_speed(frames, 0.5, 1.0), 0.5, 1e-12);
  EXPECT_EQ(mean_speed(frames, 2.0, 3.0), 0.0);
}

TEST(Teams, WallContactsFollowTheDiscsAndBoxes) {
  // Three discs and one box (ids -1..-4), then the walls (-5..-8).
  const std::vector<Contact> c = {{1, 1, -1}, {2, -4, 2}, {3, 3, -5}, {4, -8, 1}, {5, 0, -6}, {6, 1, 2}};
  EXPECT_EQ(robot_wall_contacts(c, 4), 2u);
  EXPECT_EQ(robot_wall_contacts(c, 0), 4u);  // no discs or boxes: every shape is a wall
}

}  // namespace
}  // namespace cohort::metrics
