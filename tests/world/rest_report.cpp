// world_rest_report: the robots at rest around a still ball under noisy vision (Real 1, Real 2,
// Real 4, a team of five; tests/world/rest_outcome.h), on the printed start and on `seeds`
// jittered starts, one row each: the mean speed over the last 2 s, the worst distance error and
// facing over them, and whether the run meets the thresholds. Not a test: it asserts nothing.
//
//   build/tests/world/world_rest_report [seeds (10)]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "tests/world/rest_outcome.h"

using namespace cohort::world_test;

int main(int argc, char** argv) {
  const int seeds = argc > 1 ? std::atoi(argv[1]) : 10;
  const double deg = std::acos(-1.0) / 180;
  std::printf(
      "last 2 s: mean speed [m/s], largest |distance - 1.2| [m], largest mean / any |facing| [deg]\n");
  std::printf("%-12s %-7s | %6s | %6s | %5s %5s | %s\n", "case", "start", "speed", "dist", "face", "any",
              "result");
  int failed = 0, runs = 0;
  for (const RestCase& c : rest_cases())
    for (int seed = 0; seed <= seeds; ++seed) {
      const RestOutcome o = judge_rest(run_rest_case(c, seed));
      const std::string fail = rest_failures(o);
      failed += !fail.empty(), ++runs;
      std::printf("%-12s %-7s | %6.3f | %6.3f | %5.1f %5.1f | %s\n", c.name,
                  seed ? ("seed " + std::to_string(seed)).c_str() : "printed", o.speed, o.worst_distance,
                  o.worst_facing / deg, o.worst_facing_any / deg, fail.empty() ? "pass" : fail.c_str());
      std::fflush(stdout);
    }
  std::printf("%d of %d runs at rest\n", runs - failed, runs);
  return 0;
}
