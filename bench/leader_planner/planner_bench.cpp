// planner_bench: OMPL planning time per replan of the search planner (budget: median <= 2 ms).
//
// The world is the 12 x 8 m field with the kind of clutter the target-loss graphs use (discs and
// boxes on and between the lawnmower lanes); the footprint is 0.25 m plus 0.15 m clearance.
// Queries are random start/goal pairs whose straight segment is blocked, i.e. exactly the replans
// that reach OMPL (a free straight leg costs one swept-disc check). First the distribution over
// many replans is printed (median, 90th percentile, max), then Google Benchmark's timings follow.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <random>
#include <vector>

#include "components/leader_planner/approach_planner.h"
#include "components/leader_planner/ompl_planner.h"
#include "components/leader_planner/search_planner.h"

using namespace cohort::planner;

namespace {

// CPU time of this thread [ms]: unlike wall time, it leaves out preemption by other processes.
double thread_ms() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

struct Stats {
  std::vector<double> v;
  double at(double q) {
    std::sort(v.begin(), v.end());
    return v[static_cast<std::size_t>(q * (v.size() - 1))];
  }
};

const Rect kField{{-6, -4}, {6, 4}};
const Rect kBounds{{-7, -5}, {7, 5}};

ObstacleMap clutter() {
  ObstacleMap m(0.25 + 0.15);
  m.add(DiscObstacle{{0.0, -2.8}, 0.5});
  m.add(DiscObstacle{{-2.5, 1.5}, 0.4});
  m.add(DiscObstacle{{3.0, 0.0}, 0.6});
  m.add(DiscObstacle{{-4.0, -1.0}, 0.3});
  m.add(BoxObstacle{{-1.0, 0.0}, 1.5, 0.25, 0.0});
  m.add(BoxObstacle{{2.0, 2.8}, 0.4, 0.8, 0.6});
  m.add(BoxObstacle{{4.5, -2.0}, 0.3, 1.0, 0.0});
  return m;
}

std::vector<PlanRequest> blocked_queries(const ObstacleMap& m, int n, std::uint32_t seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> ux(-5.5, 5.5), uy(-3.5, 3.5);
  std::vector<PlanRequest> out;
  while (static_cast<int>(out.size()) < n) {
    PlanRequest r;
    r.start = {ux(gen), uy(gen)};
    r.goal = {ux(gen), uy(gen)};
    if (!m.point_free(r.start) || !m.point_free(r.goal) || m.segment_free(r.start, r.goal)) continue;
    r.bounds = kBounds;
    r.seed = plan_seed(seed, out.size());
    r.max_iterations = 5000;
    out.push_back(r);
  }
  return out;
}

void print_distribution() {
  const ObstacleMap m = clutter();
  plan_path(m, blocked_queries(m, 1, 1)[0]);  // one-time OMPL set-up (console handler) not counted
  const std::vector<PlanRequest> qs = blocked_queries(m, 2000, 2013);
  Stats wall, cpu, iterations;
  int failed = 0;
  for (const PlanRequest& q : qs) {
    const double c0 = thread_ms();
    const auto t0 = std::chrono::steady_clock::now();
    const PlanResult r = plan_path(m, q);
    wall.v.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    cpu.v.push_back(thread_ms() - c0);
    iterations.v.push_back(r.iterations);
    if (!r.ok()) ++failed;
  }
  std::printf("OMPL replans (straight line blocked), %zu queries, 7 obstacles (budget: median <= 2 ms):\n",
              qs.size());
  std::printf("  wall: median %.3f ms  p90 %.3f ms  p99 %.3f ms  max %.3f ms\n", wall.at(0.5), wall.at(0.9),
              wall.at(0.99), wall.at(1));
  std::printf("  cpu:  median %.3f ms  p90 %.3f ms  p99 %.3f ms  max %.3f ms\n", cpu.at(0.5), cpu.at(0.9),
              cpu.at(0.99), cpu.at(1));
  std::printf("  RRT-Connect iterations: median %.0f, max %.0f; failures %d\n", iterations.at(0.5),
              iterations.at(1), failed);

  // Whole search-planner replans (two legs, straight where free) along a search of the field.
  SearchState s;
  SearchConfig c;
  Stats step_wall;
  P2 robot{4.3, -3.1};
  int with_ompl = 0;
  for (int k = 0; k < 400; ++k) {
    s.path.clear();  // force a replan from here
    const auto t0 = std::chrono::steady_clock::now();
    with_ompl += search_step(s, c, m, kField, robot, k * 0.1, 7).ompl_plans > 0;
    step_wall.v.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    if (s.path.size() >= 2) robot = s.path[1];  // jump to the next vertex
  }
  std::printf("search_step replans (2 legs), %zu (%d used OMPL): wall median %.3f ms  max %.3f ms\n",
              step_wall.v.size(), with_ompl, step_wall.at(0.5), step_wall.at(1));

  // The approach detour per NMPFC step (10 Hz): the barrier of graphs/target_loss/behind_the_gap.yaml
  // and the field's walls; robots start behind the gap and move 0.15 m a step (1.5 m/s) toward the
  // waypoint until the line to the ball is clear. Steps that plan and steps that only check.
  ObstacleMap gap(0.25 + 0.15);
  for (double y : {-2.5, -2.0, -1.5, -1.0, -0.5, 0.5, 1.0, 1.5, 2.0, 2.5})
    gap.add(DiscObstacle{{-2.0, y}, 0.3});
  for (const auto& w : wall_boxes(kField)) gap.add(w);
  Stats plan_cpu, check_cpu;
  for (int run = 0; run < 200; ++run) {
    ApproachState a;
    const ApproachConfig ac;
    P2 r{-3.7, -0.5 + run * 0.005};
    for (int k = 0; k < 200; ++k) {
      const double c0 = thread_ms();
      const ApproachStep st = approach_step(a, ac, gap, kField, r, {2.2, 0}, k * 0.1, run + 1);
      (st.replanned ? plan_cpu : check_cpu).v.push_back(thread_ms() - c0);
      if (!st.detour) break;
      const P2 to = st.waypoint - r;
      r = r + (std::min(0.15, norm(to)) / std::max(norm(to), 1e-9)) * to;
    }
  }
  std::printf(
      "approach_step, 200 runs behind a barrier's gap: %zu planning steps cpu median %.3f ms  max %.3f ms; "
      "%zu checking steps cpu median %.4f ms  max %.3f ms\n\n",
      plan_cpu.v.size(), plan_cpu.at(0.5), plan_cpu.at(1), check_cpu.v.size(), check_cpu.at(0.5),
      check_cpu.at(1));
}

void BM_OmplReplan(benchmark::State& state) {
  const ObstacleMap m = clutter();
  const std::vector<PlanRequest> qs = blocked_queries(m, 256, 7);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(plan_path(m, qs[i]));
    i = (i + 1) % qs.size();
  }
}
BENCHMARK(BM_OmplReplan)->Unit(benchmark::kMicrosecond);

void BM_StraightLeg(benchmark::State& state) {
  const ObstacleMap m = clutter();
  PlanRequest r;
  r.start = {-5, -3.8};
  r.goal = {5, -3.8};
  r.bounds = kBounds;
  for (auto _ : state) benchmark::DoNotOptimize(plan_path(m, r));
}
BENCHMARK(BM_StraightLeg)->Unit(benchmark::kMicrosecond);

void BM_SweptDiscCheck(benchmark::State& state) {
  const ObstacleMap m = clutter();
  for (auto _ : state) benchmark::DoNotOptimize(m.segment_free({-5, -2.8}, {5, -2.8}));
}
BENCHMARK(BM_SweptDiscCheck);

}  // namespace

int main(int argc, char** argv) {
  print_distribution();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
