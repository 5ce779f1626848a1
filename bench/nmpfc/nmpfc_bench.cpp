// One robot's NMPFC solve with the exact (reverse-mode) gradient against the honest baseline:
// central differences on the same cost code. N robots on the paper's 12 x 8 m field.
//
//   BM_NmpfcSolve/exact/N     20 RPROP iterations, exact gradient (the paper's iteration count)
//   BM_NmpfcSolve/fd/N        20 RPROP iterations, central differences (2 * 3 Nc costs each)
//   BM_NmpfcSolve/exact100/N  100 iterations, exact gradient: must be cheaper than fd/N
//   BM_NmpfcSolve/default/N   the component's defaults for a team of N (up to 100 iterations, early stop)
//   BM_NmpfcSolve/exact_crowd/N, fd_crowd/N  every mate within reach (nothing culled): the worst case
//   BM_NmpfcCost/N, BM_NmpfcCostGradient/N: one evaluation, to see what a gradient costs
// Every solve variant runs all its iterations (tol = 0) and includes the prediction (prepare).
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

#include "components/nmpfc/controller.h"
#include "components/nmpfc/team.h"

using namespace cohort::nmpfc;

namespace {

// Robot 0 solves; the others stand on a jittered grid over the field (>= ~1 m apart, as real
// robots would be), moving slowly. The ball rolls so that every term of (18) is active.
Problem field(int robots, bool crowd = false) {
  std::mt19937 gen(42);
  std::uniform_real_distribution<double> u(-1, 1);
  Problem p;
  p.mode = CostMode::Track;
  p.pose = Pose{-2.0, 0.5, 0.3};
  p.previous = BodyCmd{0.8, 0.2, 0.1};
  p.dt = 0.1;
  p.center = TargetState{Vec2(0, 0), Vec2(0.3, 0.1)};
  const int cols = robots <= 3 ? 2 : (robots <= 10 ? 4 : 6);
  const int rows = (robots + cols - 1) / cols;
  const double cw = 12.0 / cols, ch = 8.0 / rows;
  for (int j = 0; j + 1 < robots; ++j) {
    const int cell = j + 1;  // cell 0 is around the solving robot
    const Vec2 centre(-6 + cw * (cell % cols + 0.5), -4 + ch * (cell / cols + 0.5));
    p.mates[p.n_mates++] =
        Mate{centre + Vec2(0.3 * cw * u(gen), 0.3 * ch * u(gen)), Vec2(0.2 * u(gen), 0.2 * u(gen))};
  }
  if (crowd)  // all mates in a 2.4 m disc around the robot, at least 0.5 m from it
    for (int j = 0; j < p.n_mates; ++j) {
      const double a = 2.399963 * j, r = 0.6 + 1.8 * std::sqrt((j + 0.5) / p.n_mates);
      p.mates[j].position = p.pose.position() + r * Vec2(std::cos(a), std::sin(a));
    }
  p.obstacles[p.n_obstacles++] = DiscObstacle{{-1.5, 1.5}, 0.3};
  p.obstacles[p.n_obstacles++] = DiscObstacle{{3, -2}, 0.5};
  return p;
}

Config config(Gradient g, int iterations) {
  Config c;
  c.gradient = g;
  c.rprop.iterations = iterations;
  c.rprop.tol = 0;  // run every iteration: the comparison is per iteration
  return c;
}

void run_solve(benchmark::State& state, const Config& c, bool crowd = false) {
  const Problem p = field(static_cast<int>(state.range(0)), crowd);
  const Controls start = hold(p.previous, c.cost.nc);
  Solution s;
  for (auto _ : state) {
    s = solve(c, p, start);
    benchmark::DoNotOptimize(s);
  }
  state.counters["iterations"] = s.stats.iterations;
  state.counters["evaluations"] = s.stats.evaluations;
  state.counters["cost"] = s.stats.final;
}

void BM_NmpfcSolve(benchmark::State& state, Gradient g, int iterations) {
  run_solve(state, config(g, iterations));
}

void BM_NmpfcSolveCrowd(benchmark::State& state, Gradient g) {
  run_solve(state, config(g, 20), true);
}

void BM_NmpfcSolveDefault(benchmark::State& state) {
  Config c;  // as the component configures a team of N: D_M and the close zone for its ring
  c.cost = for_team(c.cost, static_cast<int>(state.range(0)));
  run_solve(state, c);
}

void BM_NmpfcCost(benchmark::State& state, bool gradient) {
  const Config c;
  const Problem p = field(static_cast<int>(state.range(0)));
  Scene s;
  prepare(c, p, s);
  Controls u = hold(p.previous, c.cost.nc), g;
  for (auto _ : state) {
    u[0] += 1e-12;  // a new point each time
    benchmark::DoNotOptimize(gradient ? cost_and_gradient(c.cost, s, u, g) : cost(c.cost, s, u));
  }
  state.counters["mates_kept"] = s.n_mates;
}

}  // namespace

BENCHMARK_CAPTURE(BM_NmpfcSolve, exact, Gradient::Exact, 20)->Arg(3)->Arg(10)->Arg(30);
BENCHMARK_CAPTURE(BM_NmpfcSolve, fd, Gradient::CentralDifference, 20)->Arg(3)->Arg(10)->Arg(30);
BENCHMARK_CAPTURE(BM_NmpfcSolve, exact100, Gradient::Exact, 100)->Arg(3)->Arg(10)->Arg(30);
BENCHMARK_CAPTURE(BM_NmpfcSolveCrowd, exact, Gradient::Exact)
    ->Name("BM_NmpfcSolve/exact_crowd")
    ->Arg(3)
    ->Arg(10)
    ->Arg(30);
BENCHMARK_CAPTURE(BM_NmpfcSolveCrowd, fd, Gradient::CentralDifference)
    ->Name("BM_NmpfcSolve/fd_crowd")
    ->Arg(3)
    ->Arg(10)
    ->Arg(30);
BENCHMARK(BM_NmpfcSolveDefault)->Name("BM_NmpfcSolve/default")->Arg(3)->Arg(10)->Arg(30);
BENCHMARK_CAPTURE(BM_NmpfcCost, value, false)->Name("BM_NmpfcCost")->Arg(3)->Arg(10)->Arg(30);
BENCHMARK_CAPTURE(BM_NmpfcCost, gradient, true)->Name("BM_NmpfcCostGradient")->Arg(3)->Arg(10)->Arg(30);

BENCHMARK_MAIN();
