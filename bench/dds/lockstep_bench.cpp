// What lockstep costs: Simulation 1 (graphs/paper/sim1_convergence.yaml, 20 s) split into its four
// processes (plant and three robots) in lockstep over DDS on loopback (`cohort launch`), against
// the same graph in one process (`cohort run`), alternately, each run as fast as possible.
//
// Each process prints its run loop's simulated and wall seconds (after the start barrier); the
// split run's wall time is its slowest process's. Counters (medians over the iterations):
// one_x_real_time and split_x_real_time (simulated seconds per wall second), split_vs_one (their
// ratio), split_total_s (the whole launch: start-up, discovery, barrier, run, exit), and per
// simulated second how often a robot and the plant waited on their peers and the reports sent.
// Budget: the split run at >= 20x real time on the 2-core machine (budget_met 1 or 0).
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace {

const std::string kCohort = std::string(COHORT_BINARY_DIR) + "/cohort";
const std::string kSim1 = std::string(COHORT_SOURCE_DIR) + "/graphs/paper/sim1_convergence.yaml";

/// One process's figures, from its stderr.
struct Figures {
  double sim_s = 0, wall_s = 0;  // "... 20.000 s simulated in 1.053 s wall ..."
  double waits_per_s = 0;        // "... waited on its peers 818 times (40.9 per simulated second)"
  double reports = 0;            // "...; 2269 reports sent"
};

/// The number that ends just before `pos` in `line` (after the last space before it).
double number_before(const std::string& line, std::size_t pos) {
  const std::size_t space = line.rfind(' ', pos - 1);
  return std::strtod(line.c_str() + (space == std::string::npos ? 0 : space + 1), nullptr);
}

/// The figures of every process whose lines `output` holds, by the "[name] " in front of its
/// lines ("" for a process run alone).
std::vector<std::pair<std::string, Figures>> parse(const std::string& output) {
  std::vector<std::pair<std::string, Figures>> all;
  auto of = [&](const std::string& name) -> Figures& {
    for (auto& [n, f] : all)
      if (n == name) return f;
    all.emplace_back(name, Figures{});
    return all.back().second;
  };
  std::size_t at = 0;
  while (at < output.size()) {
    std::size_t end = output.find('\n', at);
    if (end == std::string::npos) end = output.size();
    const std::string line = output.substr(at, end - at);
    at = end + 1;
    const std::string name = line.rfind("[", 0) == 0 ? line.substr(1, line.find(']') - 1) : "";
    if (const std::size_t s = line.find(" s simulated in "); s != std::string::npos) {
      of(name).sim_s = number_before(line, s);
      of(name).wall_s = std::strtod(line.c_str() + s + std::strlen(" s simulated in "), nullptr);
    }
    if (const std::size_t w = line.find(" times ("); w != std::string::npos)
      of(name).waits_per_s = std::strtod(line.c_str() + w + std::strlen(" times ("), nullptr);
    if (const std::size_t r = line.find(" reports sent"); r != std::string::npos)
      of(name).reports = number_before(line, r);
  }
  return all;
}

/// Runs a shell command; its stderr and stdout, and the wall time it took [s].
std::string run(const std::string& cmd, double& wall_s) {
  const auto t0 = std::chrono::steady_clock::now();
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  std::string out;
  if (p) {
    char buf[4096];
    while (std::size_t n = std::fread(buf, 1, sizeof buf, p)) out.append(buf, n);
    pclose(p);
  }
  wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

static void BM_LockstepSim1(benchmark::State& state) {
  const std::string domain = std::to_string(1 + (static_cast<unsigned>(getpid()) + 200) % 230);
  std::vector<double> one_x, split_x, total, robot_waits, plant_waits, reports;
  for (auto _ : state) {
    double wall = 0;
    const auto one = parse(run(kCohort + " run " + kSim1, wall));
    const auto split = parse(run(kCohort + " launch " + kSim1 + " --domain " + domain, wall));
    if (one.size() != 1 || split.size() != 4 || one[0].second.wall_s <= 0) {
      state.SkipWithError("a run did not print its figures");
      return;
    }
    one_x.push_back(one[0].second.sim_s / one[0].second.wall_s);
    double slowest = 0, waits = 0, sent = 0;
    for (const auto& [name, f] : split) {
      slowest = std::max(slowest, f.wall_s);
      if (name == "plant")
        plant_waits.push_back(f.waits_per_s);
      else
        waits += f.waits_per_s / 3;
      sent += f.reports;
    }
    split_x.push_back(split[0].second.sim_s / slowest);
    total.push_back(wall);
    robot_waits.push_back(waits);
    reports.push_back(sent / split[0].second.sim_s);
  }
  const double s = median(split_x), o = median(one_x);
  state.counters["one_x_real_time"] = o;
  state.counters["split_x_real_time"] = s;
  state.counters["split_vs_one"] = s / o;
  state.counters["split_total_s"] = median(total);
  state.counters["robot_waits_per_sim_s"] = median(robot_waits);
  state.counters["plant_waits_per_sim_s"] = median(plant_waits);
  state.counters["reports_per_sim_s"] = median(reports);
  state.counters["budget_met"] = s >= 20 ? 1 : 0;
}
BENCHMARK(BM_LockstepSim1)->Iterations(5)->UseRealTime()->Unit(benchmark::kSecond);
