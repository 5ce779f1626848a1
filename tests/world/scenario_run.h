// Runs a graph of graphs/paper/ in process and collects what the scenario tests judge: the true
// poses and ball (frames for the metrics library), the plant's collisions and the estimators'
// Sigma_Merged.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "components/metrics/formation_metrics.h"

namespace cohort::world_test {

struct RunSpec {
  std::string graph;                   ///< path relative to the repository top
  std::string text;                    ///< when set, the graph's text, read as the file `graph`
  std::vector<std::string> overrides;  ///< "component.param=value"
  std::uint64_t seed = 1;
  double frame_period = 0.1;  ///< how often a frame is taken [s]
};

struct Run {
  std::vector<metrics::Frame> frames;      ///< truth, every frame_period
  std::vector<metrics::Contact> contacts;  ///< every collision the plant reported
  std::uint32_t collisions_total = 0;      ///< the plant's count at the end
  metrics::Series observed_merged_det;     ///< estimator_1's det Sigma_Merged of accepted observations
  double sim_s = 0, wall_s = 0;
};

/// Loads and runs the graph; fails the current test (and returns an empty run) if it does not load.
Run run_scenario(const RunSpec& spec);

/// The printed start moved by up to 0.15 m and 0.3 rad per robot, drawn from a generator seeded
/// by scenario index and seed, so the Jittered tests and world_scenario_report run the same starts.
/// A line start keeps its 1 m spacing free of overlaps (robots 0.5 m wide).
std::vector<metrics::RobotSample> jittered_start(std::vector<metrics::RobotSample> robots, int scenario,
                                                 int seed);

/// `plant.robots=[[id, x, y, theta], ...]` for these poses.
std::string robots_override(const std::vector<metrics::RobotSample>& robots);

}  // namespace cohort::world_test
