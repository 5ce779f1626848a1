// Random starts for teams of any size on the paper's field (graphs/team/team.yaml), and the graph
// text that runs them: what world_team_report and team_test run.
#pragma once

#include <string>
#include <vector>

#include "components/metrics/formation_metrics.h"

namespace cohort::world_test {

/// A static disc obstacle [m].
struct Disc {
  double x = 0, y = 0, radius = 0;
};

/// n robots (ids 1..n) drawn uniformly on the 12 x 8 m field at least 0.6 m inside its walls,
/// every pair at least 1 m apart and every robot at least 1.5 m from the ball, headings uniform
/// in [-pi, pi). The generator is seeded by n and seed alone: the same call gives the same start.
std::vector<metrics::RobotSample> random_team_start(int n, int seed, metrics::Point ball);

/// count discs of radius 0.3 m, each on the way from a randomly chosen robot to the ball (on
/// the line between them, up to 0.2 m to its side), at least 1.9 m from the ball (clear of the
/// 1.2 m ring with room for a robot), 0.7 m from every robot's start and 1.1 m from each other.
/// Fewer when the start leaves no such place (robots too close to the ball).
std::vector<Disc> random_discs_on_the_way(const std::vector<metrics::RobotSample>& robots,
                                          metrics::Point ball, int count, int seed);

/// A top-level graph of graphs/team/team.yaml with these robots, ball and discs, `duration`
/// simulated seconds and `seed` as its clock's seed: RunSpec::text, with team_graph_file() as
/// RunSpec::graph.
std::string team_graph_text(const std::vector<metrics::RobotSample>& robots, metrics::Point ball,
                            const std::vector<Disc>& discs, double duration, int seed);

/// The file team_graph_text is read as, relative to the repository top (its include is
/// relative to it; no such file exists).
std::string team_graph_file();

}  // namespace cohort::world_test
