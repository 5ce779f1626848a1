// Robots at rest around a still ball under the real replicas' noisy cameras: the cases (Real 1,
// Real 2, Real 4 and a noisy team of five), their starts (printed and jittered) and what a run of
// one is judged by over its last 2 s.
#pragma once

#include <string>
#include <vector>

#include "tests/world/scenario_run.h"

namespace cohort::world_test {

struct RestCase {
  const char* name;
  const char* graph;
  std::vector<metrics::RobotSample> start;  ///< the graph's own start poses
  int jitter_index;                         ///< the scenario index jittered_start draws with
};

/// Real 1, Real 2, Real 4 (its ball kicked, at rest again by the end) and graphs/examples/team5_noisy.yaml.
const std::vector<RestCase>& rest_cases();

/// Runs the case from its printed start (seed 0, graph seed 1) or from the start jittered with
/// `seed` (graph seed `seed` too), as paper_scenarios_test jitters the paper's starts.
Run run_rest_case(const RestCase& c, int seed);

struct RestOutcome {
  double speed = 0;             ///< the robots' mean speed over the last 2 s [m/s]
  double worst_distance = 0;    ///< the largest |distance - 1.2| of any robot in any frame of them [m]
  double worst_facing = 0;      ///< the largest mean |facing error| of a robot over them [rad]
  double worst_facing_any = 0;  ///< the largest |facing error| of any robot in any frame [rad]
  std::size_t contacts = 0;     ///< collisions over the whole run
};

RestOutcome judge_rest(const Run& run);

/// "" when the robots are at rest (mean speed < 0.05 m/s) within 1.2 +- 0.1 m and facing the
/// ball within 5 degrees on average, with no contact; else what is missed.
std::string rest_failures(const RestOutcome& o);

}  // namespace cohort::world_test
