// Judgements of a target-loss run (the outcomes target_loss_test.cpp lists), shared by the
// scenario tests. Each adds gtest failures naming what was expected where.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "tests/target_loss/target_loss_run.h"

namespace cohort::target_loss_test {

// The settings of graphs/target_loss/team3_search.yaml and search_robot.yaml.
constexpr double kTLost = 1.0, kTFound = 0.5, kTLeader = 0.5;  ///< [s]
constexpr double kDVal = 1.2;                                  ///< [m]
constexpr double kLeaderSpeed = 1.0;                           ///< [m/s]
const double kDeg = std::acos(-1.0) / 180;
/// A follower is judged once the leader has gone straight this long [s]: after a quarter turn the
/// follower beside the leader needs about 5 s to come round (the paper's "jumps" at each turn).
constexpr double kSettle = 5.0;

/// P_val of (19c) per robot in the target-loss team: 2 behind the leader, 3 beside it.
inline double p_val_follow(std::int32_t id) {
  return id == 3 ? 0.0 : 1.0;
}

/// The least time a follower needs to move round the leader on the D_val circle from inner
/// product `from` to `to` (eq. 13's u.V~, -1 behind .. 1 ahead), the leader going straight at
/// v_leader and the follower at most v_follower: along the circle its speed relative to the
/// leader is the largest s with |V_L + s t| <= v_follower, t the circle's tangent [s].
double round_the_leader_time(double from, double to, double v_leader, double v_follower, double d_val);

/// How long a search may take, from the area and the leader's speed [s] (see the definition).
double search_bound();

/// No contact at all: robots, obstacles, walls, ball.
void expect_no_collision(const ScenarioRun& run);

/// The team leaves Track t_lost after the last sighting (within one mode-switch period), all
/// together, to `leader`. Returns the time of the switch.
double expect_search_on_time(const ScenarioRun& run, double after, std::int32_t leader);

/// The first return to Track after `after`, all robots within one period of each other; -1 if none.
double found_at(const ScenarioRun& run, double after);

/// Followers on straight stretches of the leader in [from, to]: D_val +- 0.3 m, inner product of
/// (19c) within 0.3 of -P_val. Returns the number of samples judged.
int expect_formation(const ScenarioRun& run, std::int32_t leader, const std::vector<std::int32_t>& followers,
                     double from, double to);

/// The end of the run as Sim 1 ends: every robot D_val +- 0.1 m from the ball, facing it within
/// 5 degrees, the three spread at least 90 degrees apart around it.
void expect_converged(const ScenarioRun& run);

/// One line of what happened, for the test log.
void report(const char* name, const ScenarioRun& run, double lost, double found, int straight);

}  // namespace cohort::target_loss_test
