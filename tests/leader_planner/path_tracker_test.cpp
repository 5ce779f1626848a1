// track(): speed profile, corner slow-down, acceleration bound, heading, body frame.
#include <gtest/gtest.h>

#include <cmath>

#include "components/leader_planner/path_tracker.h"

using namespace cohort::planner;

namespace {

const double kPi = std::acos(-1.0);

// A robot whose velocity follows the command exactly (the command's world velocity).
struct Sim {
  TrackerRobot robot;
  TrackerState state;
  TrackerConfig config;
  double dt = 0.02;
  double t = 0;
  double max_speed = 0;
  double max_dv = 0;
  double travelled = 0;
  TrackerCommand last;

  void step(const Polyline& path, std::uint32_t revision = 1) {
    const P2 before = state.velocity;
    last = track(state, config, path, revision, robot, dt);
    max_dv = std::fmax(max_dv, norm(last.velocity - (t == 0 ? robot.velocity : before)));
    // Body command back to world: the plant's view of it.
    const double c = std::cos(robot.theta), s = std::sin(robot.theta);
    const P2 v{c * last.v - s * last.vn, s * last.v + c * last.vn};
    robot.position = robot.position + dt * v;
    robot.theta += dt * last.w;
    robot.velocity = v;
    travelled += dt * norm(v);
    max_speed = std::fmax(max_speed, norm(v));
    t += dt;
  }
};

double polyline_distance(const Polyline& p, P2 q) {
  double best = 1e9;
  for (std::size_t i = 0; i + 1 < p.size(); ++i) best = std::fmin(best, segment_distance(q, p[i], p[i + 1]));
  return best;
}

}  // namespace

TEST(PathTracker, CornerSpeedFollowsTheArcRadius) {
  TrackerConfig c;                                                     // lookahead 0.5, lateral 0.8
  EXPECT_NEAR(corner_speed(c, kPi / 2), std::sqrt(0.8 * 0.5), 1e-12);  // R = 0.5
  EXPECT_NEAR(corner_speed(c, kPi / 3), std::sqrt(0.8 * 0.5 / std::tan(kPi / 6)), 1e-12);
  EXPECT_DOUBLE_EQ(corner_speed(c, kPi), c.min_corner_speed);  // reversal
  EXPECT_TRUE(std::isinf(corner_speed(c, 0.0)));
}

TEST(PathTracker, StraightPathCruisesThenStopsAtTheEnd) {
  Sim sim;
  const Polyline path{{0, 0}, {10, 0}};
  bool cruised = false;
  while (sim.t < 20 && !(sim.last.done && norm(sim.robot.velocity) < 1e-9)) {
    sim.step(path);
    if (std::fabs(norm(sim.robot.velocity) - 1.0) < 1e-9) cruised = true;
  }
  EXPECT_TRUE(cruised);
  EXPECT_LE(sim.max_speed, 1.0 + 1e-9);
  EXPECT_LE(sim.max_dv, sim.config.accel * sim.dt + 1e-9);
  EXPECT_LT(dist(sim.robot.position, {10, 0}), sim.config.goal_tolerance);
  // 1 s to speed up (0.5 m), 9 m at 1 m/s, 1 s to brake (0.5 m): 11 s, plus the creep to the end.
  EXPECT_GT(sim.t, 10.9);
  EXPECT_LT(sim.t, 11.8);
}

TEST(PathTracker, SlowsForARightAngle) {
  Sim sim;
  const Polyline path{{0, 0}, {5, 0}, {5, 5}};
  const double vc = corner_speed(sim.config, kPi / 2);
  double at_corner = 1e9, max_off = 0;
  while (sim.t < 20 && !sim.last.done) {
    sim.step(path);
    // Speed where the robot passes closest to the vertex.
    if (dist(sim.robot.position, {5, 0}) < 0.3) at_corner = std::fmin(at_corner, norm(sim.robot.velocity));
    max_off = std::fmax(max_off, polyline_distance(path, sim.robot.position));
  }
  EXPECT_TRUE(sim.last.done);
  EXPECT_LE(at_corner, vc + 0.05);
  EXPECT_GT(at_corner, 0.2);  // slows, does not stop
  EXPECT_LE(sim.max_dv, sim.config.accel * sim.dt + 1e-9);
  EXPECT_LT(max_off, 0.3);
}

TEST(PathTracker, FacesTheDirectionOfMotionAndCommandsInTheBodyFrame) {
  Sim sim;
  sim.robot.theta = 1.0;
  const Polyline path{{0, 0}, {10, 0}};
  for (int i = 0; i < 150; ++i) sim.step(path);
  EXPECT_LT(std::fabs(wrap_angle(sim.robot.theta)), 0.02);
  EXPECT_LE(std::fabs(sim.last.w), sim.config.turn_rate + 1e-12);

  // Facing +y while the path runs along +x: all motion is to the robot's right.
  TrackerState s;
  TrackerConfig c;
  c.turn_rate = 0;  // hold the heading for this check
  TrackerRobot r;
  r.theta = kPi / 2;
  r.velocity = {0.5, 0};
  const TrackerCommand cmd = track(s, c, path, 1, r, 0.02);
  EXPECT_NEAR(cmd.v, 0.0, 1e-12);
  EXPECT_NEAR(cmd.vn, -cmd.velocity.x, 1e-12);
  EXPECT_GT(cmd.velocity.x, 0.5);
}

// Taking over at speed (no path: stop), it brakes at `brake` (the robot's, 2 m/s^2), not at the
// comfort `accel` (1 m/s^2): 1 m/s falls by 0.04 m/s per 0.02 s step.
TEST(PathTracker, NoPathBrakesAtTheBrakingLimitOnTakeover) {
  TrackerState s;
  TrackerConfig c;
  TrackerRobot r;
  r.velocity = {1.0, 0};
  const double dt = 0.02;
  for (int k = 1; k <= 10; ++k) {
    const TrackerCommand cmd = track(s, c, {}, 0, r, dt);
    EXPECT_NEAR(cmd.velocity.x, 1.0 - k * 2.0 * dt, 1e-12);
    EXPECT_TRUE(cmd.done);
  }
}

// Once within the profile, slowing down is bounded by `accel` again: the robot at rest on a
// 2 m path speeds up at accel, and a path dropped afterwards brakes it at accel too.
TEST(PathTracker, AfterTheTakeoverBrakingIsBoundedByAccel) {
  TrackerState s;
  TrackerConfig c;
  TrackerRobot r;
  const double dt = 0.02;
  const Polyline path{{0, 0}, {2, 0}};
  track(s, c, path, 1, r, dt);  // at rest: within the profile at once
  EXPECT_FALSE(s.taking_over);
  for (int k = 0; k < 20; ++k) r.velocity = track(s, c, path, 1, r, dt).velocity;
  const double v = norm(r.velocity);
  EXPECT_NEAR(v, 21 * c.accel * dt, 1e-9);
  const TrackerCommand cmd = track(s, c, {}, 1, r, dt);
  EXPECT_NEAR(norm(cmd.velocity), v - c.accel * dt, 1e-12);
}

TEST(PathTracker, ProgressDoesNotJumpToANearbyLaterLane) {
  Sim sim;
  // A hairpin whose return lane passes 0.6 m from the start.
  const Polyline path{{0, 0}, {4, 0}, {4, 0.6}, {0, 0.6}};
  while (sim.t < 30 && !sim.last.done) sim.step(path);
  EXPECT_TRUE(sim.last.done);
  EXPECT_GT(sim.travelled, 8.0);
  EXPECT_LT(dist(sim.robot.position, {0, 0.6}), sim.config.goal_tolerance);
}

TEST(PathTracker, NewRevisionRestartsFromTheStart) {
  Sim sim;
  const Polyline a{{0, 0}, {3, 0}, {3, 3}};
  for (int i = 0; i < 250; ++i) sim.step(a, 1);
  EXPECT_EQ(sim.state.segment, 1u);
  const Polyline b{sim.robot.position, {sim.robot.position.x - 3, sim.robot.position.y}};
  sim.step(b, 2);
  EXPECT_EQ(sim.state.segment, 0u);
  EXPECT_EQ(sim.state.revision, 2u);
}
