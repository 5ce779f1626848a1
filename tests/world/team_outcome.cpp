#include "tests/world/team_outcome.h"

#include <cmath>
#include <cstdio>

namespace cohort::world_test {

namespace {
const double kDeg = std::acos(-1.0) / 180;
}

TeamOutcome judge_team(const Run& run, std::size_t discs) {
  TeamOutcome o;
  if (run.frames.empty()) return o;
  const metrics::Settings settings;  // D_val 1.2 m +- 0.1 m, facing 5 degrees
  const metrics::TeamSeries ts = metrics::evaluate(run.frames, settings);
  const metrics::Summary sum = metrics::summarize(ts, settings);
  const metrics::Frame& last = run.frames.back();
  o.robots = static_cast<int>(last.robots.size());
  const metrics::CollisionCount c = metrics::count_collisions(run.contacts);
  o.robot_robot = c.robot_robot;
  o.robot_ball = c.robot_ball;
  o.robot_wall = metrics::robot_wall_contacts(run.contacts, discs);
  o.robot_disc = c.robot_obstacle - o.robot_wall;
  o.contacts = run.collisions_total;
  for (const auto& r : sum.robots) {
    if (std::fabs(r.final_distance - settings.d_val) <= settings.distance_tolerance) ++o.on_ring;
    if (std::fabs(r.final_facing_error) <= settings.facing_tolerance) ++o.facing;
  }
  std::vector<metrics::Pose> poses;
  for (const auto& r : last.robots) poses.push_back(r.pose);
  o.worst_gap_error = metrics::worst_gap_error(poses, last.target);
  o.settle = sum.team_convergence_time;
  o.final_speed = metrics::mean_speed(run.frames, last.t - 2.0, last.t);
  return o;
}

double gap_tolerance(int n) {
  return (n <= 5 ? 15.0 : 20.0) * kDeg;
}

double settle_limit(int n) {
  return n <= 5 ? 10.0 : 15.0;
}

std::string team_failures(const TeamOutcome& o) {
  std::string s;
  char buf[128];
  if (o.contacts > 0) s += std::to_string(o.contacts) + " contacts; ";
  if (o.on_ring < o.robots) s += std::to_string(o.robots - o.on_ring) + " off the ring; ";
  if (o.facing < o.robots) s += std::to_string(o.robots - o.facing) + " not facing; ";
  if (o.worst_gap_error > gap_tolerance(o.robots)) {
    std::snprintf(buf, sizeof buf, "gap error %.1f deg; ", o.worst_gap_error / kDeg);
    s += buf;
  }
  if (!o.settle || *o.settle > settle_limit(o.robots)) {
    std::snprintf(buf, sizeof buf, "settled %s; ",
                  o.settle ? (std::to_string(*o.settle).substr(0, 5) + " s").c_str() : "never");
    s += buf;
  }
  return s;
}

}  // namespace cohort::world_test
