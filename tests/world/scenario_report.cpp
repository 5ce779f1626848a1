// world_scenario_report: the figures behind the (18a) and estimator decisions of
// components/nmpfc/README.md, measured in the whole system (Simbody plant, cameras, estimators,
// NMPFCs from graphs/paper/). For each scenario: the printed start (seed 1) and the jittered starts
// of paper_scenarios_test (seeds 1..n), one row each. Not a test: it asserts nothing.
//
//   build/tests/world/world_scenario_report [seeds] [param=value ...]
//
// A param=value is applied to nmpfc_1..3 (e.g. lambda_a=300); estimator.param=value to
// estimator_1..3.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "tests/world/scenario_run.h"

using namespace cohort;
using namespace cohort::world_test;

namespace {

const double kDeg = std::acos(-1.0) / 180;

struct Scenario {
  const char* name;
  const char* graph;
  bool noisy;
  std::vector<metrics::RobotSample> start;
};

const Scenario kScenarios[] = {
    {"sim1",
     "graphs/paper/sim1_convergence.yaml",
     false,
     {{1, {3.5, -1.8, 0}}, {2, {-3.5, -1.8, 0}}, {3, {0.0, 3.5, 0}}}},
    {"sim2",
     "graphs/paper/sim2_line_start.yaml",
     false,
     {{1, {-5.5, 0, 0}}, {2, {-4.5, 0, 0}}, {3, {-3.5, 0, 0}}}},
    {"sim4",
     "graphs/paper/sim4_keep_formation.yaml",
     false,
     {{1, {0, -1.5, 0}}, {2, {0, 1.5, 0}}, {3, {1.5, 0, 0}}}},
    {"real1",
     "graphs/paper/real1_convergence.yaml",
     true,
     {{1, {-3, 1.7, 270 * kDeg}}, {2, {0, -2, 270 * kDeg}}, {3, {3, 1.7, 270 * kDeg}}}},
    {"real2", "graphs/paper/real2_line_start.yaml", true, {{1, {2, 0, 0}}, {2, {3, 0, 0}}, {3, {4, 0, 0}}}},
    {"real4",
     "graphs/paper/real4_keep_formation.yaml",
     true,
     {{1, {0, 1.5, 0}}, {2, {0, -1.5, 0}}, {3, {-1.5, 0, 0}}}},
};

double mean_over(const metrics::Series& s, double from, double to) {
  double sum = 0;
  int n = 0;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (s.t[i] >= from && s.t[i] <= to) sum += s.v[i], ++n;
  return n ? sum / n : 0;
}

void row(const Scenario& sc, const char* label, const Run& run) {
  metrics::Settings settings;
  settings.facing_tolerance = (sc.noisy ? 10.0 : 5.0) * kDeg;
  const metrics::TeamSeries ts = metrics::evaluate(run.frames, settings);
  const metrics::Summary sum = metrics::summarize(ts, settings);
  const double t_end = run.frames.back().t, window = 2.0;
  double d_lo = 1e9, d_hi = -1e9, f_hi = 0;
  for (const auto& r : ts.robots) {
    const double d = mean_over(r.distance, t_end - window, t_end);
    metrics::Series fa = r.facing_error;
    for (double& v : fa.v) v = std::abs(v);
    d_lo = std::min(d_lo, d), d_hi = std::max(d_hi, d);
    f_hi = std::max(f_hi, mean_over(fa, t_end - window, t_end));
  }
  const auto gap = metrics::range(ts.smallest_gap, t_end - window, t_end);
  // While the ball rolls (>= 0.05 m/s): the largest |distance - D_val| of any robot [m].
  double roll = -1;
  for (const auto& f : run.frames) {
    if (std::hypot(f.target_velocity.x, f.target_velocity.y) < 0.05) continue;
    for (const auto& r : f.robots) roll = std::max(roll, std::abs(metrics::distance(r.pose, f.target) - 1.2));
  }
  std::printf(
      "%-6s %-8s | %6.1f %6.1f | %5.3f %5.3f | %5.1f | %5.3f | %6s | %3u %4.2f | %5.2f\n", sc.name, label,
      mean_over(ts.smallest_gap, t_end - window, t_end) / kDeg, gap ? gap->min / kDeg : -1, d_lo, d_hi,
      f_hi / kDeg, metrics::mean_speed(run.frames, t_end - window, t_end),
      sum.team_convergence_time ? std::to_string(*sum.team_convergence_time).substr(0, 5).c_str() : "never",
      run.collisions_total, sum.min_pair_distance, roll);
  for (const auto& c : run.contacts) std::printf("    contact at %.2f s: %d - %d\n", c.t, c.a, c.b);
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  const int seeds = argc > 1 ? std::atoi(argv[1]) : 3;
  std::vector<std::string> overrides;
  for (int a = 2; a < argc; ++a) {
    std::string arg = argv[a];
    std::string family = "nmpfc";
    if (arg.rfind("estimator.", 0) == 0) family = "estimator", arg = arg.substr(10);
    for (int id = 1; id <= 3; ++id) overrides.push_back(family + "_" + std::to_string(id) + "." + arg);
  }
  std::printf(
      "last 2 s: smallest gap mean/min [deg], robots' mean distance lo/hi [m], worst mean facing [deg],\n");
  std::printf("mean speed [m/s]; team convergence time [s]; collisions; closest pair over the run [m];\n");
  std::printf("while the ball rolls (>= 0.05 m/s) the largest |distance - 1.2| [m] (-1: it never rolls)\n");
  std::printf("%-6s %-8s | %6s %6s | %5s %5s | %5s | %5s | %6s | %3s %4s | %5s\n", "scen", "start", "gap",
              "min", "d_lo", "d_hi", "face", "speed", "conv", "col", "pair", "roll");
  // WORLD_GRAPH=<graph>: trace that graph alone (every second: t, then x y d per robot).
  if (const char* g = std::getenv("WORLD_GRAPH")) {
    RunSpec spec;
    spec.graph = g;
    spec.overrides = overrides;
    spec.frame_period = 0.5;
    for (const auto& f : run_scenario(spec).frames) {
      std::printf("  t %5.1f ball %6.2f %6.2f%s", f.t, f.target.x, f.target.y,
                  f.target_present ? "" : " (absent)");
      for (const auto& r : f.robots)
        std::printf(" | %6.2f %6.2f %5.2f", r.pose.x, r.pose.y, metrics::distance(r.pose, f.target));
      std::printf("\n");
    }
    return 0;
  }
  for (int which = 0; which < 6; ++which) {
    const Scenario& sc = kScenarios[which];
    RunSpec spec;
    spec.graph = sc.graph;
    spec.overrides = overrides;
    const Run printed = run_scenario(spec);
    row(sc, "printed", printed);
    // WORLD_TRACE=<scenario>: every frame of its printed start (t, then x y d per robot).
    const char* trace = std::getenv("WORLD_TRACE");
    if (trace && std::string(trace) == sc.name)
      for (const auto& f : printed.frames) {
        std::printf("  t %5.1f", f.t);
        for (const auto& r : f.robots)
          std::printf(" | %6.2f %6.2f %5.2f", r.pose.x, r.pose.y, metrics::distance(r.pose, f.target));
        std::printf("\n");
      }
    for (int seed = 1; seed <= seeds; ++seed) {
      // The same jitter as paper_scenarios_test's Jittered suite.
      const std::vector<metrics::RobotSample> robots = jittered_start(sc.start, which, seed);
      RunSpec js = spec;
      js.seed = static_cast<std::uint64_t>(seed);
      js.overrides.push_back(robots_override(robots));
      row(sc, ("seed " + std::to_string(seed)).c_str(), run_scenario(js));
    }
  }
  return 0;
}
