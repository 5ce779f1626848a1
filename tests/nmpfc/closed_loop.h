// A small kinematic closed loop for the NMPFC library alone: ideal omnidirectional robots that
// follow their body-frame commands exactly, every robot running its own solve at the control
// rate on the true states of the others. No framework, no dynamics: seconds for a 20 s scenario.
#pragma once

#include <functional>
#include <vector>

#include "components/nmpfc/controller.h"

namespace cohort::nmpfc::test {

struct LoopSetup {
  Config config;  ///< every robot's controller
  /// Scale config's D_M and close zone for the team's size as the component does (team.h); off,
  /// the paper's constants for any team (the decisions' runs).
  bool team_scaling = false;
  std::vector<double> p_val;  ///< per robot (empty: config's)
  std::vector<Pose> start;    ///< initial poses
  TargetState target;         ///< the ball, moving at constant velocity
  /// Follow mode: index of the leader robot (-1: everyone tracks the target). The leader is
  /// not controlled by the NMPFC; it drives with leader_velocity(t) (world frame) facing it.
  int leader = -1;
  /// Noise of the target estimate every robot sees (white, Gaussian, seeded): position [m] and
  /// velocity [m/s] standard deviations, as a noisy camera and estimator would give.
  double target_position_noise = 0, target_velocity_noise = 0;
  unsigned noise_seed = 1;
  std::function<Vec2(double)> leader_velocity;
  double rate = 10;                 ///< control rate [Hz]
  double duration = 25;             ///< [s]
  double substep = 0.002;           ///< plant integration and collision check step [s]
  double collision_distance = 0.5;  ///< centres closer than this are a collision [m]
  // Convergence: the first time from which every robot stays within these until the end
  // (in Follow mode: the followers, relative to the leader; speed relative to the leader's).
  double distance_tol = 0.1;              ///< |d - D_val| [m]
  double facing_tol = 5.0 * kPi / 180.0;  ///< [rad]
  double speed_tol = 0.05;                ///< [m/s]
  /// Called after each solve: time, robot index, what it solved and the solution.
  std::function<void(double, int, const Problem&, const Controls&, const Solution&)> observer;
};

struct LoopResult {
  int collisions = 0;           ///< pairs that came closer than collision_distance (each onset)
  double min_separation = 1e9;  ///< smallest centre distance of any pair [m]
  double converged_at = -1;     ///< see LoopSetup; -1 if not converged at the end
  std::vector<Pose> final_pose;
  std::vector<double> final_distance, final_facing, final_speed;  ///< to the target (leader)
  std::vector<Vec2> final_velocity;
  double mean_iterations = 0;       ///< RPROP iterations per solve
  double max_speed = 0, max_w = 0;  ///< largest commanded |(v, vn)| [m/s] and |w| [rad/s]
  double late_speed = 0;            ///< mean robot speed over the last 5 s [m/s]
  int solves = 0;
};

LoopResult run_loop(const LoopSetup& s);

/// The Sim 1, Sim 2, Real 1, Real 2 starts of the paper (robots 1, 2, 3).
std::vector<Pose> sim1_start();
std::vector<Pose> sim2_start();
std::vector<Pose> real1_start();
std::vector<Pose> real2_start();

/// n robots uniformly on the 12 x 8 m field, at least 1 m apart and 1.5 m from the origin, random
/// headings, seeded.
std::vector<Pose> random_start(int n, unsigned seed);

/// The start with each coordinate moved by up to `jitter` [m] (heading by jitter rad), seeded.
std::vector<Pose> jittered(std::vector<Pose> start, double jitter, unsigned seed);

}  // namespace cohort::nmpfc::test
