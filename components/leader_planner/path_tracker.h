// The searching leader's reactive controller: follows a polyline with an omnidirectional base.
//
// Each step it projects the robot on the path (progress never runs backwards within one path),
// steers toward a carrot `lookahead` further along, and picks a speed that is at most the cruise
// speed, low enough to take every corner ahead and to stop at the path's end, under a limit on
// the rate of change of the world velocity vector (which bounds braking, speeding up and
// turning alike). The robot faces its direction of motion, with bounded turn rate and turn
// acceleration.
//
// Corner speed: steering at a carrot L ahead rounds a corner of turn angle phi into roughly an
// arc tangent to both segments L from the vertex, of radius R = L / tan(phi / 2); taking it at
// v = sqrt(a_lat R) keeps the centripetal acceleration at a_lat. A reversal (phi -> pi) gives
// R -> 0, so the robot nearly stops there, as it must.
#pragma once

#include <cstdint>

#include "components/leader_planner/plane.h"

namespace cohort::planner {

struct TrackerConfig {
  double speed = 1.0;  ///< cruise speed [m/s] (paper: 1 in simulation, 0.5 real)
  double accel = 1.0;  ///< largest change of the velocity vector [m/s^2]
  /// Largest change of the velocity vector from taking over (the robot moving as the NMPFC drove
  /// it) until the robot is first within the speed profile: the robot's own braking, the NMPFC's
  /// a_max, so a leader handed the lead at speed toward a wall stops in time [m/s^2]. Never
  /// below `accel`; afterwards `accel` alone (corners as before).
  double brake = 2.0;
  double lateral_accel = 0.8;     ///< centripetal acceleration allowed in corners [m/s^2]
  double min_corner_speed = 0.1;  ///< floor of the corner speed [m/s]
  double lookahead = 0.5;         ///< carrot distance along the path [m]
  double goal_tolerance = 0.05;   ///< stop within this distance of the path's end [m]
  double turn_rate = 3.0;         ///< largest yaw rate [rad/s]
  double turn_accel = 8.0;        ///< largest yaw acceleration [rad/s^2]
  double heading_gain = 3.0;      ///< yaw rate per heading error [1/s]
  double face_speed = 0.05;       ///< below this speed the heading is held [m/s]
};

/// What the tracker remembers between steps.
struct TrackerState {
  bool active = false;         ///< false: the next step starts from the robot's measured velocity
  std::uint32_t revision = 0;  ///< revision of the path being followed
  std::size_t segment = 0;     ///< segment the robot was last projected on
  P2 velocity;                 ///< last commanded world velocity [m/s]
  double w = 0;                ///< last commanded yaw rate [rad/s]
  double heading = 0;          ///< heading held while (nearly) still [rad]
  bool taking_over = false;    ///< since activation, not yet within the speed profile: brake at `brake`
};

/// The robot as the tracker sees it.
struct TrackerRobot {
  P2 position;       ///< [m]
  double theta = 0;  ///< heading [rad]
  P2 velocity;       ///< measured world velocity [m/s], used when (re)starting
  double w = 0;      ///< measured yaw rate [rad/s]
};

/// One command.
struct TrackerCommand {
  double v = 0;            ///< forward speed, body frame [m/s]
  double vn = 0;           ///< sideways speed, body frame, positive left [m/s]
  double w = 0;            ///< yaw rate [rad/s]
  P2 velocity;             ///< the same velocity in the world frame [m/s]
  double speed_limit = 0;  ///< speed the profile allowed here [m/s]
  bool done = false;       ///< at the end of the path (or no path)
};

/// One step of dt [s] following `path` (revision numbers it; a new number restarts progress).
TrackerCommand track(TrackerState& s, const TrackerConfig& c, const Polyline& path, std::uint32_t revision,
                     const TrackerRobot& robot, double dt);

/// Speed allowed at the corner between two segments turning by `phi` [rad] (see file comment).
double corner_speed(const TrackerConfig& c, double phi);

/// Wraps an angle to [-pi, pi) [rad].
double wrap_angle(double a);

}  // namespace cohort::planner
