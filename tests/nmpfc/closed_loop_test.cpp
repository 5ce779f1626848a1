// The controller in a kinematic closed loop (closed_loop.h): the paper's scenarios with the
// default settings, and the runs that back each decision documented in components/nmpfc/README.md.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "tests/nmpfc/closed_loop.h"

using namespace cohort::nmpfc;
using namespace cohort::nmpfc::test;

namespace {

// 20 jittered seeds per line start (with the printed start, the 21 runs of the README's table);
// the sanitizer build, which only looks for memory and UB errors and runs much slower, checks 4.
#if defined(__SANITIZE_ADDRESS__)
constexpr int kSeeds = 4;
#else
constexpr int kSeeds = 20;
#endif
constexpr double kJitter = 0.05;    // [m] and [rad]
constexpr unsigned kTeamSeeds = 8;  // random starts per team size

LoopSetup scenario(std::vector<Pose> start, double v_max) {
  LoopSetup s;
  s.start = std::move(start);
  s.config.limits.v_max = v_max;
  return s;
}

void expect_converged(const LoopSetup& s, const LoopResult& r, const std::string& what) {
  EXPECT_EQ(r.collisions, 0) << what;
  EXPECT_GE(r.converged_at, 0) << what << ": not converged at the end";
  EXPECT_LE(r.converged_at, 20.0) << what;
  for (std::size_t i = 0; i < r.final_distance.size(); ++i) {
    EXPECT_NEAR(r.final_distance[i], s.config.cost.d_val, 0.1) << what << " robot " << i + 1;
    EXPECT_LE(std::fabs(r.final_facing[i]), 5 * kPi / 180) << what << " robot " << i + 1;
    EXPECT_LT(r.final_speed[i], 0.05) << what << " robot " << i + 1;
  }
}

/// The smallest angular gap between the robots around the target at the origin [deg].
double smallest_gap_degrees(const LoopResult& r) {
  std::vector<double> a;
  for (const Pose& p : r.final_pose) a.push_back(std::atan2(p.y, p.x));
  std::sort(a.begin(), a.end());
  double g = 360;
  for (std::size_t i = 0; i < a.size(); ++i)
    g = std::min(g, ((i + 1 < a.size() ? a[i + 1] : a[0] + 2 * kPi) - a[i]) * 180 / kPi);
  return g;
}

/// The largest difference of an angular gap between neighbours from 360 / n [deg].
double gap_error_degrees(const LoopResult& r) {
  std::vector<double> a;
  for (const Pose& p : r.final_pose) a.push_back(std::atan2(p.y, p.x));
  std::sort(a.begin(), a.end());
  const double even = 360.0 / a.size();
  double e = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    e = std::max(e, std::fabs(((i + 1 < a.size() ? a[i + 1] : a[0] + 2 * kPi) - a[i]) * 180 / kPi - even));
  return e;
}

double gap_degrees(const LoopResult& r, int a, int b) {
  const double pa = std::atan2(r.final_pose[a].y, r.final_pose[a].x);
  const double pb = std::atan2(r.final_pose[b].y, r.final_pose[b].x);
  return std::fabs(angle_diff(pa, pb)) * 180 / kPi;
}

}  // namespace

TEST(NmpfcClosedLoop, Sim1AndReal1ConvergeAtRestFacingTheBall) {
  const LoopSetup sim1 = scenario(sim1_start(), 1.5);
  const LoopResult a = run_loop(sim1);
  expect_converged(sim1, a, "Sim 1");
  const LoopSetup real1 = scenario(real1_start(), 0.7);
  const LoopResult b = run_loop(real1);
  expect_converged(real1, b, "Real 1");
  // Spread around the ball: no two robots within D_M of each other.
  EXPECT_GT(a.min_separation, 1.5);
  RecordProperty("sim1_converged_s", std::to_string(a.converged_at));
  RecordProperty("real1_converged_s", std::to_string(b.converged_at));
}

TEST(NmpfcClosedLoop, LineStartsNeverCollide) {
  struct Line {
    const char* name;
    std::vector<Pose> start;
    double v_max;
  };
  const Line lines[] = {{"Sim 2", sim2_start(), 1.5}, {"Real 2", real2_start(), 0.7}};
  for (const Line& line : lines) {
    double worst_time = 0, closest = 1e9;
    for (int seed = -1; seed < kSeeds; ++seed) {
      LoopSetup s = scenario(seed < 0 ? line.start : jittered(line.start, kJitter, seed), line.v_max);
      const LoopResult r = run_loop(s);
      const std::string what =
          std::string(line.name) + (seed < 0 ? " exact" : " seed " + std::to_string(seed));
      EXPECT_EQ(r.collisions, 0) << what << ", closest " << r.min_separation;
      EXPECT_GE(r.converged_at, 0) << what;
      EXPECT_LE(r.converged_at, 20.0) << what;
      // Spread around the ball (the spread term; without it two robots stop at D_M, ~77 deg).
      EXPECT_GE(smallest_gap_degrees(r), 90) << what;
      worst_time = std::max(worst_time, r.converged_at);
      closest = std::min(closest, r.min_separation);
    }
    RecordProperty(std::string(line.name) + " closest_m", std::to_string(closest));
    RecordProperty(std::string(line.name) + " slowest_s", std::to_string(worst_time));
  }
}

TEST(NmpfcClosedLoop, LambdaAKeepsALoneRobotOnDvalAndSpreadsAPair) {
  // A lone robot stays exactly on D_val whatever lambda_a: eq. 17 is held at D_val inside it, so
  // (18a) pulls no robot inside the circle. As printed (at the range) (18a) pulls it with
  // 3 lambda_a / D_val at D_val (normalised): 750 > lambda_0 = 505 with lambda_a = 300.
  LoopSetup lone = scenario({{-4, 0, 0}}, 1.5);
  EXPECT_NEAR(run_loop(lone).final_distance[0], 1.2, 0.005);
  lone.config.cost.w.a = 3000;
  EXPECT_NEAR(run_loop(lone).final_distance[0], 1.2, 0.005);
  lone.config.cost.w.a = 300;
  lone.config.cost.uncertainty = Uncertainty::Ranges;
  EXPECT_LT(run_loop(lone).final_distance[0], 1.1);

  // Two robots arriving side by side: mates alone leave them about D_M apart (~77 degrees on the
  // 1.2 m circle); (18a) is best at 90 degrees (crossed lines of sight), the spread term at 180;
  // with equal weights they settle in between.
  LoopSetup pair = scenario({{-4, 0.4, 0}, {-4, -0.4, 0}}, 1.5);
  const double with = gap_degrees(run_loop(pair), 0, 1);
  pair.config.cost.w.a = 0;
  pair.config.cost.w.spread = 0;
  const double without = gap_degrees(run_loop(pair), 0, 1);
  EXPECT_GT(with, 95);
  EXPECT_LT(with, 130);
  EXPECT_NEAR(without, 77, 5);
  RecordProperty("pair_gap_deg", std::to_string(with));
  RecordProperty("pair_gap_deg_without_18a_and_spread", std::to_string(without));
}

TEST(NmpfcClosedLoop, PrintedVariantsFail) {
  // (18c) with theta(k): the turn rate has no gradient, the robots do not end facing the ball.
  LoopSetup facing = scenario(sim1_start(), 1.5);
  facing.config.cost.facing = Facing::Current;
  EXPECT_LT(run_loop(facing).converged_at, 0);
  // (18e) as printed, |1 - d/D_M|, is a V with its bottom at D_M: mates pull each other to
  // exactly 1.5 m, which three robots on the 1.2 m circle cannot all be, so they never settle.
  LoopSetup literal = scenario(sim1_start(), 1.5);
  literal.config.cost.proximity = Proximity::Literal;
  const LoopResult l = run_loop(literal);
  EXPECT_LT(l.converged_at, 0);
  EXPECT_GT(l.late_speed, 0.05);
}

TEST(NmpfcClosedLoop, WithoutTheRestTermRobotsKeepCirclingTheBall) {
  // From the line, robots reach the circle with sideways speed; only the change of control
  // costs, so without the rest term most keep circling at D_val, facing the ball.
  // (LineStartsNeverCollide shows the defaults at rest by 20 s in every one of these runs.)
  double speed = 0;
  int converged = 0;
  const int runs = kSeeds >= 20 ? 10 : 6;  // no rest: slower solves, so fewer under sanitizers
  for (int seed = -1; seed + 1 < runs; ++seed) {
    LoopSetup s = scenario(seed < 0 ? sim2_start() : jittered(sim2_start(), kJitter, seed), 1.5);
    s.config.cost.w.rest = 0;
    const LoopResult r = run_loop(s);
    speed += r.late_speed / runs;
    converged += r.converged_at >= 0;
    for (double d : r.final_distance) EXPECT_NEAR(d, 1.2, 0.1);
  }
  EXPECT_LT(converged, runs / 2.0);
  EXPECT_GT(speed, 0.05);  // the speed below which a robot counts as at rest
  RecordProperty("late_speed_without_rest", std::to_string(speed));
}

TEST(NmpfcClosedLoop, FollowerPlaceFollowsTheSignOfNineteenC) {
  // Sim 3's layout: robot 2 leads, driving -x at 1 m/s; followers use cost (19).
  for (double p_val : {1.0, 0.0, -1.0}) {
    LoopSetup s;
    s.start = {{4.3, 0, kPi}, {4.3, -3.1, kPi}, {4.3, 5.1, kPi}};
    s.leader = 1;
    s.p_val = {p_val, 0.0, 0.0};
    s.leader_velocity = [](double t) { return t < 1 ? Vec2(0, 0) : Vec2(-1.0, 0); };
    s.duration = 14;
    const LoopResult r = run_loop(s);
    EXPECT_EQ(r.collisions, 0);
    const Vec2 rel = r.final_pose[0].position() - r.final_pose[1].position();  // eq. 13: follower - leader
    EXPECT_NEAR(rel.norm(), 1.2, 0.05) << p_val;
    // (19c) is met at u . V~ = -P_val with u along follower - leader and V~ = (-1, 0).
    EXPECT_NEAR(rel.normalized().dot(Vec2(-1, 0)), -p_val, 0.1) << p_val;
    EXPECT_LE(std::fabs(r.final_facing[0]), 5 * kPi / 180);
    EXPECT_NEAR((r.final_velocity[0] - Vec2(-1, 0)).norm(), 0, 0.05) << "keeps pace";
  }
}

TEST(NmpfcClosedLoop, KeepsTheFormationAroundAMovingBall) {
  // Sim 4's layout, the ball kicked to 0.5 m/s along +x.
  LoopSetup s = scenario({{0, -1.5, kPi / 2}, {0, 1.5, -kPi / 2}, {1.5, 0, kPi}}, 1.5);
  s.p_val = {0, 0, 1};
  s.target = TargetState{Vec2(0, 0), Vec2(0.5, 0)};
  s.duration = 15;
  const LoopResult r = run_loop(s);
  EXPECT_EQ(r.collisions, 0);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_NEAR(r.final_distance[i], 1.2, 0.1) << i;
    EXPECT_LE(std::fabs(r.final_facing[i]), 5 * kPi / 180) << i;
    EXPECT_NEAR((r.final_velocity[i] - Vec2(0.5, 0)).norm(), 0, 0.05) << i;
  }
  // Robot 3 (P_val = 1) ends in front of the ball: u = ball - robot opposite to V.
  const Vec2 ball = Vec2(0.5 * 15, 0);
  EXPECT_GT(r.final_pose[2].x, ball.x() + 1.0);
}

TEST(NmpfcClosedLoop, ANoisyEstimateOfAStillBallKeepsTheCircle) {
  // Real 1 with the estimate jittering by 3 cm and 0.08 m/s (as the noisy-vision replicas give):
  // below still_speed the ball counts as still, so (18d) stays off and rest means rest. Speeds
  // are means over three noise seeds (one seed's late speed varies by ~20 %).
  LoopSetup s = scenario(real1_start(), 0.7);
  s.target_position_noise = 0.03;
  s.target_velocity_noise = 0.08;
  s.duration = 30;
  double late = 0;
  for (unsigned seed = 1; seed <= 3; ++seed) {
    s.noise_seed = seed;
    const LoopResult r = run_loop(s);
    EXPECT_EQ(r.collisions, 0);
    for (std::size_t i = 0; i < 3; ++i) {
      EXPECT_NEAR(r.final_distance[i], 1.2, 0.1) << i;
      EXPECT_LE(std::fabs(r.final_facing[i]), 10 * kPi / 180) << i;
    }
    late += r.late_speed / 3;
  }
  EXPECT_LT(late, 0.2);
  s.config.cost.still_speed = 0;  // the ramp from zero: the noise drives (18d) and the rest term
  s.config.cost.moving_speed = 0.2;
  double ramp = 0;
  for (unsigned seed = 1; seed <= 3; ++seed) {
    s.noise_seed = seed;
    ramp += run_loop(s).late_speed / 3;
  }
  EXPECT_GT(ramp, late * 1.3);
  RecordProperty("late_speed", std::to_string(late));
  RecordProperty("late_speed_ramp_from_zero", std::to_string(ramp));
}

TEST(NmpfcClosedLoop, TeamsOfAnySizeRingTheBallEvenly) {
  // Random starts on the field (closed_loop.h), the controller scaled to the team (team.h): every
  // robot on D_val facing the ball, no collision, neighbours within 15 deg of 360 / n (20 for 10).
  // With the paper's D_M = 1.5 m and close zone 0.8 m, wider than ten robots' spacing on the
  // 1.2 m circle (0.74 m), the ten are not all on it.
  for (int n : {2, 5, 10}) {
    for (unsigned seed = 1; seed <= kTeamSeeds; ++seed) {
      LoopSetup s = scenario(random_start(n, seed), 1.5);
      s.team_scaling = true;
      const std::string what = std::to_string(n) + " robots, seed " + std::to_string(seed);
      const LoopResult r = run_loop(s);
      expect_converged(s, r, what);
      EXPECT_LE(r.converged_at, n <= 5 ? 10.0 : 15.0) << what;
      EXPECT_LE(gap_error_degrees(r), n <= 5 ? 15 : 20) << what;
      RecordProperty("gap_error_deg_" + std::to_string(n) + "_" + std::to_string(seed),
                     std::to_string(gap_error_degrees(r)));
    }
  }
  LoopSetup paper = scenario(random_start(10, 1), 1.5);
  const LoopResult r = run_loop(paper);
  double farthest = 0;
  for (double d : r.final_distance) farthest = std::max(farthest, std::fabs(d - 1.2));
  EXPECT_GT(farthest, 0.1) << "the paper's constants ring ten robots: the scaling is no longer needed";
}
