// Formation metrics of the paper's figures, as plain functions over poses and time series.
//
// A pure library: no framework, no messages, no outside dependency. The integration tests of the
// paper's scenarios and the recording tools (`cohort metrics`) compute the same numbers with it.
//
// Instant metrics take the robots' poses and a target point (the ball, or the leader in target
// absence); `evaluate` turns a run (a list of frames) into time series; `summarize` reduces those
// to the figures a scenario is judged by.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

namespace cohort::metrics {

struct Point {
  double x = 0, y = 0;  ///< [m] or [m/s]
};
struct Pose {
  double x = 0, y = 0;  ///< [m]
  double theta = 0;     ///< heading [rad]
};
/// A symmetric 2x2 covariance [m^2].
struct Cov {
  double xx = 0, xy = 0, yy = 0;
  double det() const { return xx * yy - xy * xy; }
};

// --- one robot, one instant ------------------------------------------------------------------
/// ||P_t^Rn||, eq. 10: distance from the robot's centre to the target [m].
double distance(const Pose& robot, const Point& target);
/// delta(theta_Rn, theta_t^Rn) of (18c): bearing of the target (eq. 12) minus the heading, in
/// (-pi, pi] [rad]. Zero when the robot faces the target.
double facing_error(const Pose& robot, const Point& target);
/// P~ . V~ of (18d): unit vector from the robot to the target (eq. 11) dotted with the target's
/// unit velocity (eq. 8). -1: the target moves towards the robot; 0: beside it; 1: away. Zero
/// when the target moves slower than min_speed [m/s] (the term is inactive then).
double inner_product(const Pose& robot, const Point& target, const Point& target_velocity,
                     double min_speed = 0.05);

// --- the team, one instant -------------------------------------------------------------------
/// Eq. 17 rotated into the world: diag(K1 d^2, K2 d) along and across the robot's line of sight
/// to the target; d is held at least d_min [m].
Cov observation_covariance(const Pose& robot, const Point& target, double k1, double k2, double d_min = 0.05);
/// Sigma_Merged^perp: (sum of the robots' inverse covariances)^-1 [m^2]; zero with no robots.
Cov merged_covariance(const std::vector<Pose>& robots, const Point& target, double k1, double k2);
/// Smallest centre distance between two robots [m]; +infinity with fewer than two.
double min_pairwise_distance(const std::vector<Pose>& robots);
/// Angles between neighbouring robots around the target, counter-clockwise, summing to 2 pi
/// [rad]; empty with no robots, {2 pi} with one.
std::vector<double> angular_gaps(const std::vector<Pose>& robots, const Point& target);
/// The smallest of angular_gaps [rad]; 2 pi with fewer than two robots.
double smallest_gap(const std::vector<Pose>& robots, const Point& target);

// --- time series -----------------------------------------------------------------------------
/// Samples (t, v) in increasing time.
struct Series {
  std::vector<double> t;  ///< [s]
  std::vector<double> v;
  void add(double time, double value) {
    t.push_back(time);
    v.push_back(value);
  }
  std::size_t size() const { return t.size(); }
  bool empty() const { return t.empty(); }
};

/// Smallest and largest value over [from, to] [s]; nullopt if no sample falls inside.
struct Range {
  double min = 0, max = 0;
};
std::optional<Range> range(const Series& s, double from, double to);
/// The last value at or before t [s]; nullopt before the first sample.
std::optional<double> value_at(const Series& s, double t);
/// The first time from which |v - goal| <= tolerance holds to the end of the series; nullopt if
/// the last sample is outside.
std::optional<double> convergence_time(const Series& s, double goal, double tolerance);
/// The first time from which every series is within its goal +- tolerance to the end (the
/// series must share their time stamps); nullopt if they never all settle.
struct Band {
  const Series* series = nullptr;
  double goal = 0, tolerance = 0;
};
std::optional<double> convergence_time(const std::vector<Band>& bands);

// --- a run -----------------------------------------------------------------------------------
struct RobotSample {
  int id = 0;
  Pose pose;
};
/// The world at one instant.
struct Frame {
  double t = 0;  ///< [s]
  std::vector<RobotSample> robots;
  bool target_present = true;  ///< false: no target metrics in this frame
  Point target;                ///< [m]
  Point target_velocity;       ///< [m/s]
};

struct Settings {
  double k1 = 0.01;                  ///< K1 of eq. 17 [1]
  double k2 = 0.0012;                ///< K2 of eq. 17 [m]
  double d_val = 1.2;                ///< the wanted distance to the target [m]
  double distance_tolerance = 0.1;   ///< converged when |distance - d_val| <= this [m]
  double facing_tolerance = 0.0873;  ///< and |facing error| <= this [rad] (5 degrees)
  double min_speed = 0.05;           ///< slower targets have no inner product [m/s]
};

struct RobotSeries {
  int id = 0;
  Series distance;       ///< [m]
  Series facing_error;   ///< [rad]
  Series inner_product;  ///< P~ . V~
};
struct TeamSeries {
  std::vector<RobotSeries> robots;  ///< in order of first appearance
  Series merged_det;                ///< det Sigma_Merged [m^4]
  Series min_pair_distance;         ///< [m]
  Series smallest_gap;              ///< [rad]
};
/// Time series of every metric over the frames that have a target (min_pair_distance over all).
TeamSeries evaluate(const std::vector<Frame>& frames, const Settings& s);

struct RobotSummary {
  int id = 0;
  double final_distance = 0;      ///< [m]
  double final_facing_error = 0;  ///< [rad]
  double final_inner_product = 0;
  std::optional<double> convergence_time;  ///< distance and facing within tolerance from then on [s]
};
struct Summary {
  std::vector<RobotSummary> robots;
  double initial_merged_det = 0;                ///< [m^4]
  double final_merged_det = 0;                  ///< [m^4]
  double min_pair_distance = 0;                 ///< over the whole run [m]
  double final_smallest_gap = 0;                ///< [rad]
  std::optional<double> team_convergence_time;  ///< the last robot's [s]
};
Summary summarize(const TeamSeries& series, const Settings& s);

// --- collisions ------------------------------------------------------------------------------
/// A contact that began: ids as the plant reports them (robot id > 0, 0 the ball, < 0 obstacles).
struct Contact {
  double t = 0;  ///< [s]
  int a = 0, b = 0;
};
struct CollisionCount {
  std::size_t total = 0;
  std::size_t robot_robot = 0;
  std::size_t robot_ball = 0;
  std::size_t robot_obstacle = 0;
  std::size_t ball_obstacle = 0;
  std::optional<double> first;  ///< time of the first [s]
};
CollisionCount count_collisions(const std::vector<Contact>& contacts);

// --- teams of any size ------------------------------------------------------------------------
/// The largest |gap - 2 pi / N| over the angular_gaps of N robots around the target [rad]: how
/// far the team is from spreading evenly; 0 with fewer than two robots.
double worst_gap_error(const std::vector<Pose>& robots, const Point& target);
/// The robots' mean speed over the frames stamped in [from, to] [m/s]: each robot's displacement
/// from the frame before over its interval, averaged over robots and frames (robots matched by
/// position in the frames); 0 when no frame falls inside.
double mean_speed(const std::vector<Frame>& frames, double from, double to);
/// Contacts of a robot with the field's walls, where the plant numbers `shapes` discs and boxes
/// before the walls (shape k is id -(k+1)).
std::size_t robot_wall_contacts(const std::vector<Contact>& contacts, std::size_t shapes);

}  // namespace cohort::metrics
