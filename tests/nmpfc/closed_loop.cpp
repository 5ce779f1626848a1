#include "tests/nmpfc/closed_loop.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "components/nmpfc/team.h"

namespace cohort::nmpfc::test {

LoopResult run_loop(const LoopSetup& s) {
  const int n = static_cast<int>(s.start.size());
  std::vector<Pose> pose = s.start;
  std::vector<BodyCmd> cmd(n);
  std::vector<Vec2> vel(n, Vec2::Zero());
  std::vector<Controls> warm(n, Controls::Zero());
  std::vector<bool> has_warm(n, false);
  std::vector<bool> close(n * n, false);
  TargetState target = s.target;
  LoopResult res;
  const double period = 1.0 / s.rate;
  const int substeps = std::max(1, static_cast<int>(std::lround(period / s.substep)));
  const double h = period / substeps;
  const int steps = static_cast<int>(std::lround(s.duration * s.rate));
  double iterations = 0;
  double ok_since = -1;
  std::mt19937 noise(s.noise_seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  double late_sum = 0;
  int late_count = 0;

  for (int k = 0; k < steps; ++k) {
    const double t = k * period;
    // Every robot solves on the same snapshot.
    std::vector<BodyCmd> next(n);
    const bool follow = s.leader >= 0;
    TargetState seen = target;
    seen.position += s.target_position_noise * Vec2(gauss(noise), gauss(noise));
    seen.velocity += s.target_velocity_noise * Vec2(gauss(noise), gauss(noise));
    for (int r = 0; r < n; ++r) {
      if (r == s.leader) {
        const Vec2 v = s.leader_velocity ? s.leader_velocity(t) : Vec2::Zero();
        const double heading = v.norm() > 1e-9 ? std::atan2(v.y(), v.x()) : pose[r].theta;
        next[r] = body_command(v, angle_diff(heading, pose[r].theta) / period, pose[r].theta);
        continue;
      }
      Config c = s.config;
      if (s.team_scaling) c.cost = for_team(c.cost, n);
      if (!s.p_val.empty()) c.cost.p_val = s.p_val[r];
      Problem p;
      p.mode = follow ? CostMode::Follow : CostMode::Track;
      p.pose = pose[r];
      p.previous = cmd[r];
      p.dt = period;
      p.center = follow ? TargetState{pose[s.leader].position(), vel[s.leader]} : seen;
      for (int j = 0; j < n; ++j) {
        if (j == r) continue;
        p.mates[p.n_mates++] = Mate{pose[j].position(), vel[j]};
      }
      const Controls start = has_warm[r] ? shift(warm[r], c.cost.nc) : hold(cmd[r], c.cost.nc);
      const Solution sol = solve(c, p, start);
      if (s.observer) s.observer(t, r, p, start, sol);
      warm[r] = sol.u;
      has_warm[r] = true;
      next[r] = sol.command;
      iterations += sol.stats.iterations;
      ++res.solves;
      res.max_speed = std::max(res.max_speed, std::hypot(sol.command.v, sol.command.vn));
      res.max_w = std::max(res.max_w, std::fabs(sol.command.w));
    }
    cmd = next;

    // Convergence check at the control instant.
    bool ok = true;
    for (int r = 0; r < n; ++r) {
      if (r == s.leader) continue;
      const Vec2 c = follow ? pose[s.leader].position() : target.position;
      const Vec2 cv = follow ? vel[s.leader] : target.velocity;
      const Vec2 rel = c - pose[r].position();
      const double face = std::fabs(angle_diff(pose[r].theta, std::atan2(rel.y(), rel.x())));
      ok = ok && std::fabs(rel.norm() - s.config.cost.d_val) <= s.distance_tol && face <= s.facing_tol &&
           (vel[r] - cv).norm() < s.speed_tol;
    }
    if (t >= s.duration - 5)
      for (int r = 0; r < n; ++r) late_sum += vel[r].norm(), ++late_count;
    if (ok && ok_since < 0) ok_since = t;
    if (!ok) ok_since = -1;

    // Ideal omnidirectional plant: the body command held over the period.
    for (int q = 0; q < substeps; ++q) {
      for (int r = 0; r < n; ++r) {
        pose[r].theta += h * cmd[r].w;
        vel[r] = world_velocity(cmd[r], pose[r].theta);
        pose[r].x += h * vel[r].x();
        pose[r].y += h * vel[r].y();
      }
      target = step_target(target, 1.0, h);
      for (int a = 0; a < n; ++a)
        for (int b = a + 1; b < n; ++b) {
          const double d = (pose[a].position() - pose[b].position()).norm();
          res.min_separation = std::min(res.min_separation, d);
          const bool now = d < s.collision_distance;
          if (now && !close[a * n + b]) ++res.collisions;
          close[a * n + b] = now;
        }
    }
  }
  res.converged_at = ok_since;
  res.late_speed = late_count ? late_sum / late_count : 0;
  res.mean_iterations = res.solves ? iterations / res.solves : 0;
  res.final_pose = pose;
  for (int r = 0; r < n; ++r) {
    const Vec2 rel = (s.leader >= 0 ? pose[s.leader].position() : target.position) - pose[r].position();
    res.final_distance.push_back(rel.norm());
    res.final_facing.push_back(angle_diff(pose[r].theta, std::atan2(rel.y(), rel.x())));
    res.final_speed.push_back(vel[r].norm());
    res.final_velocity.push_back(vel[r]);
  }
  return res;
}

std::vector<Pose> sim1_start() {
  return {{3.5, -1.8, 0}, {-3.5, -1.8, 0}, {0, 3.5, 0}};
}
std::vector<Pose> sim2_start() {
  return {{-5.5, 0, 0}, {-4.5, 0, 0}, {-3.5, 0, 0}};
}
std::vector<Pose> real1_start() {
  const double down = 1.5 * kPi;  // "all robots were 270 degrees oriented"
  return {{-3, 1.7, down}, {0, -2, down}, {3, 1.7, down}};
}
std::vector<Pose> real2_start() {
  return {{2, 0, 0}, {3, 0, 0}, {4, 0, 0}};
}

std::vector<Pose> jittered(std::vector<Pose> start, double jitter, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-jitter, jitter);
  for (Pose& p : start) {
    p.x += u(gen);
    p.y += u(gen);
    p.theta += u(gen);
  }
  return start;
}

std::vector<Pose> random_start(int n, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> x(-5.5, 5.5), y(-3.5, 3.5), heading(-kPi, kPi);
  std::vector<Pose> out;
  while (static_cast<int>(out.size()) < n) {
    const Pose p{x(gen), y(gen), heading(gen)};
    bool free = p.position().norm() >= 1.5;
    for (const Pose& q : out) free = free && (q.position() - p.position()).norm() >= 1.0;
    if (free) out.push_back(p);
  }
  return out;
}

}  // namespace cohort::nmpfc::test
