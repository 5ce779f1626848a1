// What a run of graphs/team/team.yaml is judged by (the thresholds of random starts for teams of
// any size): contacts, the ring, facing, the spread, the settling time and the final motion.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "tests/world/scenario_run.h"

namespace cohort::world_test {

struct TeamOutcome {
  int robots = 0;
  std::size_t robot_robot = 0, robot_disc = 0, robot_wall = 0, robot_ball = 0;
  std::size_t contacts = 0;      ///< of any kind, the plant's count
  int on_ring = 0;               ///< robots ending within 1.2 +- 0.1 m of the ball
  int facing = 0;                ///< robots ending with |facing error| <= 5 degrees
  double worst_gap_error = 0;    ///< at the end, against 360 / N [rad]
  std::optional<double> settle;  ///< the slowest robot's convergence time (ring and facing) [s]
  double final_speed = 0;        ///< mean speed over the last 2 s [m/s]
};

/// The outcome of a team run with `discs` disc obstacles on the field (which decides how the
/// plant numbers its walls).
TeamOutcome judge_team(const Run& run, std::size_t discs);

/// The largest neighbour gap error a team of n may end with [rad]: 15 degrees up to 5 robots, 20
/// beyond.
double gap_tolerance(int n);
/// The latest the slowest robot of a team of n may settle [s]: 10 up to 5 robots, 15 beyond.
double settle_limit(int n);

/// "" when the outcome meets every threshold, else what it misses.
std::string team_failures(const TeamOutcome& o);

}  // namespace cohort::world_test
