#include "tests/world/team_starts.h"

#include <cmath>
#include <cstdio>
#include <random>

namespace cohort::world_test {

namespace {

const double kPi = std::acos(-1.0);
// The field (graphs/team/plant.yaml: 12 x 8 m with walls at its edge) less the margin.
const double kHalfX = 6.0 - 0.6, kHalfY = 4.0 - 0.6;

double dist(double ax, double ay, double bx, double by) {
  return std::hypot(ax - bx, ay - by);
}

bool clear_of_robots(const std::vector<metrics::RobotSample>& robots, double x, double y, double gap) {
  for (const auto& r : robots)
    if (dist(r.pose.x, r.pose.y, x, y) < gap) return false;
  return true;
}

}  // namespace

std::vector<metrics::RobotSample> random_team_start(int n, int seed, metrics::Point ball) {
  std::mt19937_64 rng(static_cast<std::uint64_t>(1'000'003) * static_cast<std::uint64_t>(n) +
                      static_cast<std::uint64_t>(seed));
  std::uniform_real_distribution<double> ux(-kHalfX, kHalfX), uy(-kHalfY, kHalfY), uh(-kPi, kPi);
  std::vector<metrics::RobotSample> robots;
  while (static_cast<int>(robots.size()) < n) {
    const double x = ux(rng), y = uy(rng), theta = uh(rng);
    if (dist(x, y, ball.x, ball.y) < 1.5 || !clear_of_robots(robots, x, y, 1.0)) continue;
    robots.push_back({static_cast<int>(robots.size()) + 1, {x, y, theta}});
  }
  return robots;
}

std::vector<Disc> random_discs_on_the_way(const std::vector<metrics::RobotSample>& robots,
                                          metrics::Point ball, int count, int seed) {
  const double radius = 0.3, from_ball = 1.9, from_robot = 0.7, between = 1.1;
  std::mt19937_64 rng(static_cast<std::uint64_t>(7'000'001) * robots.size() +
                      static_cast<std::uint64_t>(seed));
  std::uniform_int_distribution<std::size_t> which(0, robots.size() - 1);
  std::uniform_real_distribution<double> u(0.0, 1.0), side(-0.2, 0.2);
  std::vector<Disc> discs;
  for (int attempt = 0; attempt < 10000 && static_cast<int>(discs.size()) < count; ++attempt) {
    const auto& r = robots[which(rng)].pose;
    const double d = dist(r.x, r.y, ball.x, ball.y);
    if (d - from_robot < from_ball) continue;  // no room on this robot's way
    const double s = from_ball + u(rng) * (d - from_robot - from_ball);
    const double ex = (r.x - ball.x) / d, ey = (r.y - ball.y) / d, off = side(rng);
    const Disc c{ball.x + s * ex - off * ey, ball.y + s * ey + off * ex, radius};
    bool ok = std::fabs(c.x) <= kHalfX && std::fabs(c.y) <= kHalfY &&
              clear_of_robots(robots, c.x, c.y, from_robot) && dist(c.x, c.y, ball.x, ball.y) >= from_ball;
    for (const auto& o : discs) ok = ok && dist(c.x, c.y, o.x, o.y) >= between;
    if (ok) discs.push_back(c);
  }
  return discs;
}

std::string team_graph_text(const std::vector<metrics::RobotSample>& robots, metrics::Point ball,
                            const std::vector<Disc>& discs, double duration, int seed) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "clock: {mode: simulated, step: 0.001, duration: %.3f, seed: %d}\n",
                duration, seed);
  std::string s = buf;
  s += "include:\n  - file: ../../graphs/team/team.yaml\n    with:\n      robots: [";
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const auto& r = robots[i];
    std::snprintf(buf, sizeof buf, "%s[%d, %.6f, %.6f, %.6f]", i ? ", " : "", r.id, r.pose.x, r.pose.y,
                  r.pose.theta);
    s += buf;
  }
  std::snprintf(buf, sizeof buf, "]\n      ball_position: [%.6f, %.6f]\n      obstacles: [", ball.x, ball.y);
  s += buf;
  for (std::size_t i = 0; i < discs.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%s[%.6f, %.6f, %.6f]", i ? ", " : "", discs[i].x, discs[i].y,
                  discs[i].radius);
    s += buf;
  }
  return s + "]\n";
}

std::string team_graph_file() {
  return "tests/world/team_run.yaml";
}

}  // namespace cohort::world_test
