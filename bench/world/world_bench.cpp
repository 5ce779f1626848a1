// world_bench: the whole closed loop of Simulation 1 (graphs/paper/sim1_convergence.yaml: plant,
// three cameras, estimators and NMPFCs) against the plant alone, in the same process and run.
//
// "Plant alone" is the same graph file with every component but the plant removed: same plant
// parameters, rate and clock step, so the difference is what the rest of the loop costs. Each
// iteration runs the scenario's full 20 s. Counters: sim_x, simulated seconds per second of wall
// time (the real-time factor), and sim_x_cpu per second of this thread's CPU time, which the
// other users of a shared machine disturb less.
//
// BM_Team10ClosedLoop runs graphs/examples/team10.yaml (ten robots, 25 s) the same way.
//
// After the runs it prints its budgets: the closed loop at least 35x real time and at least 70%
// of the plant alone's speed, and the ten-robot loop at least 35x real time. With --world_bench_check it
// exits 1 when one is missed.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <iostream>
#include <string>
#include <vector>

#include "bench/support/paper_graphs.h"
#include "framework/exec/executor.h"
#include "framework/graph/loader.h"

namespace {

using namespace cohort;

using bench::median;
using bench::registry;
using bench::sim1;

GraphSpec plant_alone() {
  GraphSpec g = sim1();
  std::vector<ComponentSpec> keep;
  for (const auto& c : g.components)
    if (c.name == "plant") keep.push_back(c);
  g.components = keep;
  g.connections.clear();
  return g;
}

double thread_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

void run_graph(benchmark::State& state, const GraphSpec& g) {
  double sim = 0, cpu = 0;
  for (auto _ : state) {
    const double c0 = thread_cpu_s();
    Executor ex(g, registry());
    const RunResult r = ex.run({});
    cpu += thread_cpu_s() - c0;
    sim += r.sim_s;
  }
  state.counters["sim_x"] = benchmark::Counter(sim, benchmark::Counter::kIsRate);
  state.counters["sim_x_cpu"] = cpu > 0 ? sim / cpu : 0;
}

void BM_Sim1ClosedLoop(benchmark::State& state) {
  run_graph(state, sim1());
}
void BM_Sim1PlantAlone(benchmark::State& state) {
  static const GraphSpec g = plant_alone();
  run_graph(state, g);
}
const GraphSpec& team10() {
  static const GraphSpec g = bench::shipped_graph("graphs/examples/team10.yaml");
  return g;
}
void BM_Team10ClosedLoop(benchmark::State& state) {
  run_graph(state, team10());
}
BENCHMARK(BM_Sim1ClosedLoop)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Sim1PlantAlone)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Team10ClosedLoop)->Unit(benchmark::kMillisecond)->UseRealTime();

/// Real-time factors of one run of g: per wall second and per CPU second.
struct Rates {
  double wall = 0, cpu = 0;
};
Rates time_once(const GraphSpec& g) {
  const auto w0 = std::chrono::steady_clock::now();
  const double c0 = thread_cpu_s();
  Executor ex(g, registry());
  const RunResult r = ex.run({});
  const double cpu = thread_cpu_s() - c0;
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
  return {r.sim_s / wall, r.sim_s / cpu};
}

}  // namespace

int main(int argc, char** argv) {
  const bool check = bench::take_flag(argc, argv, "--world_bench_check");
  benchmark::Initialize(&argc, argv);
  if (benchmark::RunSpecifiedBenchmarks() == 0) return 0;
  benchmark::Shutdown();
  // The budgets, from runs that alternate between the two graphs so that both see the same load
  // of a shared machine; medians of seven pairs.
  const GraphSpec alone = plant_alone();
  std::vector<double> loop_w, loop_c, plant_w, plant_c;
  for (int k = 0; k < 7; ++k) {
    const Rates a = time_once(sim1()), b = time_once(alone);
    loop_w.push_back(a.wall), loop_c.push_back(a.cpu), plant_w.push_back(b.wall), plant_c.push_back(b.cpu);
  }
  std::vector<double> team_w;
  for (int k = 0; k < 3; ++k) team_w.push_back(time_once(team10()).wall);
  const double rt = median(loop_w), rt_cpu = median(loop_c), rt_team = median(team_w);
  const double ratio = rt / median(plant_w), ratio_cpu = rt_cpu / median(plant_c);
  const bool ok_rt = rt >= 35, ok_ratio = ratio >= 0.70, ok_team = rt_team >= 35;
  std::printf(
      "\nworld_bench (alternating runs, medians of 7): closed loop %.1fx real time (%.1fx per CPU second), "
      "plant alone %.1fx (%.1fx)\n",
      rt, rt_cpu, median(plant_w), median(plant_c));
  std::printf("world_bench: budget >= 35x real time: %s (%.1fx)\n", ok_rt ? "met" : "MISSED", rt);
  std::printf("world_bench: budget >= 70%% of the plant alone: %s (%.0f%% wall, %.0f%% CPU)\n",
              ok_ratio ? "met" : "MISSED", 100 * ratio, 100 * ratio_cpu);
  std::printf(
      "world_bench: budget >= 35x real time with ten robots (graphs/examples/team10.yaml, median of 3): %s "
      "(%.1fx)\n",
      ok_team ? "met" : "MISSED", rt_team);
  return check && !(ok_rt && ok_ratio && ok_team) ? 1 : 0;
}
