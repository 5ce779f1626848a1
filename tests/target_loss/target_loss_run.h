// Runs a target-loss graph in process and keeps what the tests judge: the true robot states and
// ball, every mode switch, every camera sighting, the leader planners' paths and the plant's
// contacts. Helpers then answer the scenario tests' questions from the run.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "components/metrics/formation_metrics.h"
#include "components/msgs/mode.h"
#include "components/msgs/robot.h"
#include "components/msgs/target.h"

namespace cohort::target_loss_test {

/// The truth at one instant.
struct Sample {
  double t = 0;  ///< [s]
  std::vector<msgs::RobotState> robots;
  msgs::BallTruth ball;
  const msgs::RobotState* find(std::int32_t id) const;
};

/// One mode_switch event.
struct Switch {
  double t = 0;  ///< [s]
  std::int32_t robot = 0;
  msgs::FormationMode from = msgs::FormationMode::Track, to = msgs::FormationMode::Track;
  std::int32_t leader = 0;
  std::string reason;
};

struct ScenarioRun {
  std::vector<Sample> samples;             ///< every sample_period
  std::vector<Switch> switches;            ///< every robot's, in time order
  std::vector<double> sightings;           ///< stamps of visible observations, any camera [s]
  std::vector<std::string> paths;          ///< every leader planner path, as JSON, in order
  std::vector<metrics::Contact> contacts;  ///< every contact the plant reported
  std::uint32_t collisions_total = 0;
  double mode_period = 0;                       ///< the mode switches' step period [s]
  std::map<std::int32_t, double> last_relayed;  ///< newest stamp per robot as the team heard it [s]
  double sim_s = 0, wall_s = 0;
};

struct RunSpec {
  std::string graph;                         ///< relative to the repository top
  std::vector<std::string> overrides;        ///< "component.param=value"
  std::optional<std::uint64_t> seed;         ///< replaces the graph's
  double sample_period = 0.05;               ///< [s]
  std::string heard_topic = "plant.states";  ///< what the mode switches hear (for last_relayed)
};

/// Loads and runs; fails the current test (returning an empty run) when the graph does not load.
ScenarioRun run_graph(const RunSpec& spec);

/// Newest sighting at or before t, if any [s].
std::optional<double> last_sighting(const ScenarioRun& run, double t);

/// The switches of one robot.
std::vector<Switch> switches_of(const ScenarioRun& run, std::int32_t robot);

/// Mode and leader of `robot` at time t, replayed from its switches (`initial` before the first).
std::pair<msgs::FormationMode, std::int32_t> mode_at(const ScenarioRun& run, std::int32_t robot, double t,
                                                     msgs::FormationMode initial,
                                                     std::int32_t initial_leader);

/// Samples where the leader has been moving straight (heading of its velocity within `degrees`
/// of the current one, at least `min_speed`) for the last `settle` seconds: where the followers
/// can be held to their formation.
std::vector<const Sample*> straight_stretches(const ScenarioRun& run, std::int32_t leader, double from,
                                              double to, double settle, double degrees = 5.0,
                                              double min_speed = 0.8);

/// |(p_follower - p_leader) / |.| . v_leader / |v_leader||: (19c)'s inner product.
double follow_inner_product(const msgs::RobotState& follower, const msgs::RobotState& leader);

/// Distance between two robots [m].
double distance(const msgs::RobotState& a, const msgs::RobotState& b);

/// Frames for the metrics library from the samples in [from, to].
std::vector<metrics::Frame> frames(const ScenarioRun& run, double from, double to);

}  // namespace cohort::target_loss_test
