// What the simulated world holds and how it behaves: the plant's configuration, free of Simbody
// and of the framework so that it can be built and checked anywhere.
#pragma once

#include <string>
#include <vector>

#include "components/geometry/shapes.h"

namespace cohort::plant {

/// A robot and its pose at t = 0.
struct RobotInit {
  int id = 0;        ///< robot id, >= 1 (the ball is body 0 in events and collisions)
  double x = 0;      ///< [m]
  double y = 0;      ///< [m]
  double theta = 0;  ///< heading [rad]
};

/// Adds (vx, vy) to the ball's velocity at time t: a kick.
struct Kick {
  double t = 0;   ///< [s]
  double vx = 0;  ///< [m/s]
  double vy = 0;  ///< [m/s]
};

/// A constant world-frame force on one body while t_start <= t < t_end: a hand or a stick.
struct Push {
  double t_start = 0;  ///< [s]
  double t_end = 0;    ///< [s]
  int body = 0;        ///< robot id, or 0 for the ball
  double fx = 0;       ///< [N]
  double fy = 0;       ///< [N]
};

/// Puts one body at a pose, at rest, at time t.
struct Teleport {
  double t = 0;      ///< [s]
  int body = 0;      ///< robot id, or 0 for the ball
  double x = 0;      ///< [m]
  double y = 0;      ///< [m]
  double theta = 0;  ///< [rad], ignored for the ball
};

/// Takes the ball off the field at t_remove; puts it back at rest at (x, y) at t_reinsert, or
/// never when t_reinsert <= t_remove.
struct BallRemoval {
  double t_remove = 0;    ///< [s]
  double t_reinsert = 0;  ///< [s]
  double x = 0;           ///< [m]
  double y = 0;           ///< [m]
};

/// A problem with one parameter, named as the graph names it.
struct SpecProblem {
  std::string param;
  std::string message;
};

/// The whole configuration of the world.
struct WorldSpec {
  std::vector<RobotInit> robots;
  double robot_radius = 0.25;              ///< [m]
  double robot_mass = 10.0;                ///< [kg]
  double motor_time_constant = 0.05;       ///< first-order lag from command to velocity [s]
  double max_acceleration = 3.0;           ///< linear acceleration limit [m/s^2]
  double max_angular_acceleration = 20.0;  ///< [rad/s^2]
  double max_speed = 2.0;                  ///< commands are clipped to this linear speed [m/s]
  double max_turn_rate = 8.0;              ///< commands are clipped to this turn rate [rad/s]

  bool ball_present = true;            ///< whether the ball is on the field at t = 0
  double ball_x = 0, ball_y = 0;       ///< [m]
  double ball_vx = 0, ball_vy = 0;     ///< [m/s]
  double ball_radius = 0.11;           ///< [m]
  double ball_mass = 0.45;             ///< [kg]
  double ball_friction = 0.99;         ///< B_FC: ball speed factor per friction period (eq. 7)
  double ball_friction_period = 0.04;  ///< the step T that B_FC refers to [s]

  double field_length = 12.0;      ///< along x, centred on the origin [m]
  double field_width = 8.0;        ///< along y [m]
  bool walls = false;              ///< a wall around the field
  double wall_thickness = 0.5;     ///< [m]
  std::vector<geom::Shape> discs;  ///< static disc obstacles
  std::vector<geom::Shape> boxes;  ///< static box obstacles

  double restitution = 0.5;  ///< normal restitution of every contact, in (0, 1]
  double substep = 0.005;    ///< integrator step [s]

  std::vector<Kick> kicks;
  std::vector<Push> pushes;
  std::vector<Teleport> teleports;
  std::vector<BallRemoval> ball_removals;

  /// Everything wrong with this configuration (empty when it can run).
  std::vector<SpecProblem> problems() const;
  /// Index of robot `id` in `robots`, or -1.
  int robot_index(int id) const;
  /// Ball speed decay rate equivalent to B_FC: dv/dt = -rate * v [1/s].
  double ball_decay_rate() const;
  /// Every static shape: discs, then boxes, then the four walls (if any).
  std::vector<geom::Shape> static_shapes() const;
};

}  // namespace cohort::plant
