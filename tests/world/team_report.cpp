// world_team_report: graphs/team/team.yaml from random starts (tests/world/team_starts.h) for
// teams of 2 to 12 robots, and of 3 and 5 among 3 random discs, 25 s each, the ball still at
// the centre. A table per team: the contacts by kind, the robots on the ring and facing the ball
// at the end, the worst neighbour gap error against 360/N, the slowest robot's settling time,
// the mean speed over the last 2 s, and whether the run meets the thresholds of
// tests/world/team_outcome.h. Not a test: it asserts nothing.
//
//   build/tests/world/world_team_report [seeds (5)] [--set component.param=value ...]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "tests/world/team_outcome.h"
#include "tests/world/team_starts.h"

using namespace cohort;
using namespace cohort::world_test;

namespace {

const double kDeg = std::acos(-1.0) / 180;

struct Team {
  int n;
  int discs;
};

void header(const Team& team) {
  std::printf(
      "\nN = %d%s: thresholds: 0 contacts, all on 1.2 +- 0.1 m and facing <= 5 deg, gap error <= %.0f deg, "
      "settled <= %.0f s\n",
      team.n, team.discs ? (", " + std::to_string(team.discs) + " discs").c_str() : "",
      gap_tolerance(team.n) / kDeg, settle_limit(team.n));
  std::printf("%4s | %3s %3s %3s %3s | %5s %6s | %7s | %6s | %5s | %s\n", "seed", "rr", "rd", "rw", "rb",
              "ring", "facing", "gap err", "settle", "speed", "result");
}

bool row(int seed, const TeamOutcome& o) {
  const std::string fail = team_failures(o);
  std::printf("%4d | %3zu %3zu %3zu %3zu | %2d/%-2d %3d/%-2d | %7.1f | %6s | %5.3f | %s\n", seed,
              o.robot_robot, o.robot_disc, o.robot_wall, o.robot_ball, o.on_ring, o.robots, o.facing,
              o.robots, o.worst_gap_error / kDeg,
              o.settle ? std::to_string(*o.settle).substr(0, 5).c_str() : "never", o.final_speed,
              fail.empty() ? "pass" : fail.c_str());
  std::fflush(stdout);
  return fail.empty();
}

}  // namespace

int main(int argc, char** argv) {
  const int seeds = argc > 1 ? std::atoi(argv[1]) : 5;
  std::vector<std::string> overrides;
  for (int a = 2; a + 1 < argc; a += 2)
    if (std::string(argv[a]) == "--set") overrides.push_back(argv[a + 1]);
  std::printf(
      "rr robot-robot, rd robot-disc, rw robot-wall, rb robot-ball contacts; ring, facing: robots at the\n"
      "end; gap err: worst |gap - 360/N| at the end [deg]; settle: the slowest robot's convergence [s];\n"
      "speed: mean over the last 2 s [m/s]\n");
  const Team teams[] = {{2, 0}, {3, 0}, {5, 0}, {8, 0}, {10, 0}, {12, 0}, {3, 3}, {5, 3}};
  std::vector<std::string> summary;
  const metrics::Point ball{0, 0};
  for (const Team& team : teams) {
    header(team);
    int passed = 0;
    double wall_s = 0;
    for (int seed = 1; seed <= seeds; ++seed) {
      const auto robots = random_team_start(team.n, seed, ball);
      const auto discs = random_discs_on_the_way(robots, ball, team.discs, seed);
      RunSpec spec;
      spec.graph = team_graph_file();
      spec.text = team_graph_text(robots, ball, discs, 25.0, seed);
      spec.overrides = overrides;
      spec.seed = static_cast<std::uint64_t>(seed);
      const auto t0 = std::chrono::steady_clock::now();
      const Run run = run_scenario(spec);
      wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (static_cast<int>(discs.size()) < team.discs)
        std::printf("     (seed %d: only %zu of %d discs fit)\n", seed, discs.size(), team.discs);
      passed += row(seed, judge_team(run, discs.size())) ? 1 : 0;
    }
    char buf[160];
    std::snprintf(buf, sizeof buf, "N = %2d%-9s %3d of %d pass  (%.1f s wall per run)", team.n,
                  team.discs ? (", " + std::to_string(team.discs) + " discs").c_str() : "", passed, seeds,
                  wall_s / seeds);
    std::printf("%s\n", buf);
    summary.push_back(buf);
  }
  std::printf("\n");
  for (const auto& s : summary) std::printf("%s\n", s.c_str());
  return 0;
}
