// RPROP and the solve: monotone iterations, limits always respected, warm start, the symmetric
// saddle, and the exact gradient against the finite-difference baseline.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "components/nmpfc/controller.h"
#include "components/nmpfc/limits.h"

using namespace cohort::nmpfc;

namespace {

Problem random_problem(std::mt19937& gen, CostMode mode) {
  std::uniform_real_distribution<double> u(-1, 1);
  Problem p;
  p.mode = mode;
  p.pose = Pose{4 * u(gen), 4 * u(gen), 4 * u(gen)};
  p.previous = BodyCmd{u(gen), u(gen), 2 * u(gen)};  // may exceed v_max: prepare() clamps it
  p.dt = 0.1;
  p.center = TargetState{Vec2(u(gen), u(gen)), Vec2(0.5 * u(gen), 0.5 * u(gen))};
  p.n_mates = 1 + static_cast<int>(gen() % 4);
  for (int j = 0; j < p.n_mates; ++j)
    p.mates[j] = Mate{p.pose.position() + 2 * Vec2(u(gen), u(gen)), Vec2(0.5 * u(gen), 0.5 * u(gen))};
  p.n_obstacles = static_cast<int>(gen() % 3);
  for (int l = 0; l < p.n_obstacles; ++l) {
    const Vec2 c = p.pose.position() + 2 * Vec2(u(gen), u(gen));
    p.obstacles[l] = DiscObstacle{{c.x(), c.y()}, 0.3};
  }
  return p;
}

}  // namespace

TEST(NmpfcLimits, ClampsAndStops) {
  Limits l;  // 1.5 m/s, 3 rad/s, 2 m/s^2, 12 rad/s^2
  const BodyCmd s = clamp_speed(BodyCmd{3, 4, 5}, l);
  EXPECT_NEAR(s.v, 0.9, 1e-15);
  EXPECT_NEAR(s.vn, 1.2, 1e-15);
  EXPECT_EQ(s.w, 3);
  // From (1.5, 0, 2) over 0.1 s: brake by a_max dt = 0.2 m/s and alpha_max dt = 1.2 rad/s.
  const BodyCmd stop = stop_command(BodyCmd{1.5, 0, 2}, 0.1, l);
  EXPECT_NEAR(stop.v, 1.3, 1e-15);
  EXPECT_EQ(stop.vn, 0);
  EXPECT_NEAR(stop.w, 0.8, 1e-15);
  EXPECT_TRUE(within_limits(stop, BodyCmd{1.5, 0, 2}, 0.1, l));
  EXPECT_EQ(stop_command(BodyCmd{0.1, -0.1, 0.5}, 0.1, l).v, 0);
  EXPECT_FALSE(within_limits(BodyCmd{1.5, 0, 0}, BodyCmd{0, 0, 0}, 0.1, l));
  // Change then speed: within both whenever the start was within the speeds.
  std::mt19937 gen(5);
  std::uniform_real_distribution<double> u(-4, 4);
  for (int k = 0; k < 1000; ++k) {
    const BodyCmd from = clamp_speed(BodyCmd{u(gen), u(gen), u(gen)}, l);
    const BodyCmd c = clamp_command(BodyCmd{u(gen), u(gen), u(gen)}, from, 0.1, l);
    EXPECT_TRUE(within_limits(c, from, 0.1, l)) << k;
  }
}

TEST(NmpfcRprop, EveryIterationEndsNoWorseAndLimitsHold) {
  std::mt19937 gen(3);
  std::uniform_real_distribution<double> u(-3, 3);
  for (int trial = 0; trial < 200; ++trial) {
    Config c;
    c.rprop.iterations = 40;
    c.gradient = trial % 4 == 3 ? Gradient::CentralDifference : Gradient::Exact;
    c.coordinates = trial % 5 == 4 ? Coordinates::Body : Coordinates::Target;
    c.limits.v_max = trial % 2 ? 0.7 : 1.5;
    const Problem p = random_problem(gen, trial % 3 ? CostMode::Track : CostMode::Follow);
    Controls start = Controls::Zero();
    for (int k = 0; k < 6; ++k) start[k] = u(gen);  // far outside the limits, on purpose
    std::vector<double> trace(c.rprop.iterations + 1);
    const Solution s = solve(c, p, start, trace.data());
    ASSERT_GE(s.stats.iterations, 1);
    for (int i = 0; i < s.stats.iterations; ++i)
      EXPECT_LE(trace[i + 1], trace[i]) << trial << " iteration " << i;
    EXPECT_LE(s.stats.final, s.stats.start);
    EXPECT_NEAR(s.terms.total, s.stats.final, 1e-6 * std::max(1.0, s.stats.final));
    EXPECT_TRUE(within_limits(move(s.u, 0), clamp_speed(p.previous, c.limits), p.dt, c.limits)) << trial;
    EXPECT_TRUE(within_limits(move(s.u, 1), move(s.u, 0), c.cost.T, c.limits)) << trial;
    EXPECT_EQ(s.command.v, s.u[0]);
    EXPECT_TRUE(std::isfinite(s.command.v) && std::isfinite(s.command.vn) && std::isfinite(s.command.w));
  }
}

TEST(NmpfcRprop, ExactGradientSolvesAsWellAsTheFiniteDifferenceBaseline) {
  std::mt19937 gen(9);
  double exact_sum = 0, fd_sum = 0, start_sum = 0;
  for (int trial = 0; trial < 50; ++trial) {
    Config c;
    c.rprop.iterations = 20;
    // The 10 % below is of the whole cost, part of which no 0.7 s move changes: (18a) of robots
    // up to 6 m away ((d / D_val)^3 lambda_a per step). Held at lambda_a = 100 so that part is
    // what it was when the bound was set (with 300 the same solves reach 0.915).
    c.cost.w.a = 100;
    const Problem p = random_problem(gen, CostMode::Track);
    const Controls start = hold(p.previous, c.cost.nc);
    const Solution e = solve(c, p, start);
    c.gradient = Gradient::CentralDifference;
    const Solution f = solve(c, p, start);
    exact_sum += e.stats.final;
    fd_sum += f.stats.final;
    start_sum += e.stats.start;
    // Central differences need 2n cost evaluations per iteration, the exact gradient one.
    EXPECT_LE(e.stats.evaluations, c.rprop.iterations + 1);
  }
  EXPECT_LT(exact_sum, 0.9 * start_sum);
  EXPECT_NEAR(exact_sum, fd_sum, 0.02 * fd_sum);
}

TEST(NmpfcSolve, WarmStartShiftsTheMoves) {
  Controls u = Controls::Zero();
  set_move(u, 0, BodyCmd{1, 2, 3});
  set_move(u, 1, BodyCmd{4, 5, 6});
  const Controls s = shift(u, 2);
  EXPECT_EQ(move(s, 0).v, 4);
  EXPECT_EQ(move(s, 1).w, 6);
  const Controls h = hold(BodyCmd{0.1, 0.2, 0.3}, 3);
  EXPECT_EQ(move(h, 2).vn, 0.2);
  EXPECT_EQ(h[9], 0);
  // A warm start from the previous solution is already (nearly) optimal for the same problem.
  std::mt19937 gen(1);
  const Problem p = random_problem(gen, CostMode::Track);
  Config c;
  const Solution first = solve(c, p, hold(p.previous, 2));
  const Solution again = solve(c, p, first.u);
  EXPECT_LE(again.stats.final, first.stats.final);
  EXPECT_LT(again.stats.start - again.stats.final, 0.01 * first.stats.final + 1e-9);
}

TEST(NmpfcSolve, SymmetricSaddleIsLeftOnTheLeft) {
  // A robot exactly behind a mate on the line to the target: no sideways gradient at all.
  Config c;
  Problem p;
  p.pose = Pose{-2.5, 0, 0};
  p.center = TargetState{Vec2(0, 0), Vec2(0, 0)};
  p.previous = BodyCmd{1.0, 0, 0};
  p.n_mates = 1;
  p.mates[0] = Mate{Vec2(-1.2, 0), Vec2(0, 0)};
  const Solution s = solve(c, p, hold(p.previous, 2));
  EXPECT_GT(s.command.vn, 0.05) << "passes on its left (+y when facing +x)";
  c.symmetry_break = false;
  const Solution t = solve(c, p, hold(p.previous, 2));
  EXPECT_EQ(t.command.vn, 0) << "without the rule the symmetric problem stays symmetric";
  // The mate itself (nearer to the target) is not blocked and does not dodge.
  Problem q = p;
  q.pose = Pose{-1.2, 0, 0};
  q.mates[0] = Mate{Vec2(-2.5, 0), Vec2(0, 0)};
  c.symmetry_break = true;
  EXPECT_EQ(solve(c, q, hold(BodyCmd{}, 2)).command.vn, 0);
}

TEST(NmpfcRprop, StopsWhenTheNextTryWouldRepeatARejectedOne) {
  // A mate 0.5 m away pushes the robot against its turn-rate and acceleration limits: the
  // coordinates pressed against them keep their large steps (their gradient never changes sign)
  // and every try is rejected once the coordinate that flips is at its smallest step. Before the
  // stop rule this ran to the iteration limit (all 1000 here, with tol = 0).
  Problem p;
  p.pose = Pose{-2.0, 0.5, 0.3};
  p.previous = BodyCmd{0.8, 0.2, 0.1};
  p.center = TargetState{Vec2(0, 0), Vec2(0.3, 0.1)};
  p.mates[p.n_mates++] = Mate{Vec2(-2.39, 0.18), Vec2(0, 0)};
  p.obstacles[p.n_obstacles++] = DiscObstacle{{-1.5, 1.5}, 0.3};
  Config c;
  c.rprop.iterations = 1000;
  c.rprop.tol = 0;
  const Solution s = solve(c, p, hold(p.previous, c.cost.nc));
  EXPECT_LT(s.stats.iterations, 40);
  EXPECT_LT(s.stats.final, 0.8 * s.stats.start);
  // Stopped where no try helps: starting again from there finds nothing lower.
  const Solution again = solve(c, p, s.u);
  EXPECT_GE(again.stats.final, s.stats.final * (1 - 1e-12));
}
