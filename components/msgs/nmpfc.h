// What the NMPFC planned at one step, for recording and plotting.
#pragma once

#include <cstdint>

#include "components/msgs/geometry.h"
#include "components/msgs/mode.h"
#include "components/msgs/robot.h"
#include "framework/core/msg.h"

namespace cohort::msgs {

/// Value of each cost term at the solution, summed over the horizon. In Follow mode, and in
/// Track mode while the robot follows a detour (cost (19) toward the detour's waypoint), (19a-f)
/// are reported as distance, facing, position, mates, obstacles, effort; covariance is 0.
struct NmpfcTerms {
  double covariance = 0;  ///< (18a) merged covariance determinant, plus cohort's spread term
  double distance = 0;    ///< (18b) / (19a) distance to target / leader
  double facing = 0;      ///< (18c) / (19b) facing it
  double position = 0;    ///< (18d) / (19c) place relative to its velocity
  double mates = 0;       ///< (18e) / (19d) mates, with cohort's close zone
  double obstacles = 0;   ///< (18f) / (19e) obstacles, with cohort's close zone
  double effort = 0;      ///< (18g) / (19f) change of control
  double rest = 0;        ///< cohort's rest term (velocity relative to target / leader)
  double total = 0;
  COHORT_MESSAGE("cohort::msgs::NmpfcTerms", covariance, distance, facing, position, mates, obstacles, effort,
                 rest, total)
};

/// Why the controller did (or did not) drive this step.
enum class NmpfcStatus : std::int32_t {
  Solved = 0,   ///< cmd is the optimised U(k)
  Leader = 1,   ///< Follow mode and this robot leads: no cmd (the path follower drives)
  Stopped = 2,  ///< a bad or missing input: cmd brakes within the limits, see `warnings`
};

/// Bits of NmpfcPlan::warnings: the conditions met at this step.
enum NmpfcWarning : std::uint32_t {
  kNmpfcNoTeam = 1u << 0,              ///< no team states published yet
  kNmpfcOwnMissing = 1u << 1,          ///< own id not in the team
  kNmpfcOwnNotFinite = 1u << 2,        ///< own pose or velocity NaN/inf
  kNmpfcNoTarget = 1u << 3,            ///< Track mode without a target estimate
  kNmpfcTargetNotFinite = 1u << 4,     ///< target position or velocity NaN/inf
  kNmpfcTargetAtRobot = 1u << 5,       ///< target (or leader) at zero distance
  kNmpfcLeaderMissing = 1u << 6,       ///< Follow mode, leader id not in the team
  kNmpfcLeaderNotFinite = 1u << 7,     ///< leader pose or velocity NaN/inf
  kNmpfcMateNotFinite = 1u << 8,       ///< a mate's pose or velocity NaN/inf
  kNmpfcObstacleNotFinite = 1u << 9,   ///< an obstacle NaN/inf or of negative size was left out (solved)
  kNmpfcSolutionNotFinite = 1u << 10,  ///< the optimizer produced NaN (should never happen)
};

/// One step of the NMPFC: the command, the predicted trajectory it expects, the cost terms.
struct NmpfcPlan {
  std::int32_t robot_id = 0;
  FormationMode mode = FormationMode::Track;
  std::int32_t leader_id = 0;  ///< the leader followed (Follow mode)
  NmpfcStatus status = NmpfcStatus::Solved;
  BodyVelocity command;               ///< what was sent on `cmd` (zero when not sent)
  Bounded<Pose2, 8> trajectory;       ///< predicted poses k..k+Np
  Bounded<BodyVelocity, 7> controls;  ///< the optimised moves U(k..k+Nc-1)
  NmpfcTerms terms;                   ///< at the solution
  double cost_start = 0;              ///< cost at the warm start
  std::int32_t iterations = 0;        ///< RPROP iterations run
  std::int32_t accepted = 0;          ///< of which lowered the cost
  std::int32_t evaluations = 0;       ///< cost (and gradient) evaluations
  std::uint32_t warnings = 0;         ///< NmpfcWarning bits of this step
  double stamp = 0;                   ///< [s]
  COHORT_MESSAGE("cohort::msgs::NmpfcPlan", robot_id, mode, leader_id, status, command, trajectory, controls,
                 terms, cost_start, iterations, accepted, evaluations, warnings, stamp)
};

}  // namespace cohort::msgs
