#include "components/nmpfc/controller.h"

#include <algorithm>
#include <cmath>

#include "components/nmpfc/limits.h"

namespace cohort::nmpfc {

namespace {

// Below this distance the target-centred frame's turn coupling is held constant [m].
constexpr double kMinFrameDistance = 0.3;
// Central-difference step for the baseline gradient [m/s or rad/s].
constexpr double kFdStep = 1e-6;

// The optimizer's coordinates z and the body-frame moves U = A z + o, per move:
//   (v, vn) = z0 e_r + z1 e_t        radial and tangential speed, e_r towards the centre
//   w       = z2 - z1 / d + o_w      turn rate relative to the one that keeps the bearing
// In these coordinates "circle the centre while facing it" and "approach it" are axes, so RPROP
// (which moves coordinate by coordinate) does not have to find the diagonal of the valley that
// the 1-norm facing term draws in (vn, w).
struct Frame {
  Vec2 er = Vec2(1, 0), et = Vec2(0, 1);  // body frame
  double inv_d = 0;
  double w_offset = 0;

  void to_u(const Controls& z, int nc, Controls& u) const {
    for (int c = 0; c < nc; ++c) {
      const double a = z[3 * c], b = z[3 * c + 1];
      u[3 * c] = a * er.x() + b * et.x();
      u[3 * c + 1] = a * er.y() + b * et.y();
      u[3 * c + 2] = z[3 * c + 2] - b * inv_d + w_offset;
    }
  }
  void to_z(const Controls& u, int nc, Controls& z) const {
    for (int c = 0; c < nc; ++c) {
      const Vec2 vv(u[3 * c], u[3 * c + 1]);
      z[3 * c] = er.dot(vv);
      z[3 * c + 1] = et.dot(vv);
      z[3 * c + 2] = u[3 * c + 2] - w_offset + z[3 * c + 1] * inv_d;
    }
  }
  void gradient_to_z(const Controls& gu, int nc, Controls& gz) const {
    for (int c = 0; c < nc; ++c) {
      const Vec2 gv(gu[3 * c], gu[3 * c + 1]);
      gz[3 * c] = er.dot(gv);
      gz[3 * c + 1] = et.dot(gv) - inv_d * gu[3 * c + 2];
      gz[3 * c + 2] = gu[3 * c + 2];
    }
  }
};

Frame make_frame(const Config& c, const Scene& s) {
  Frame f;
  if (c.coordinates == Coordinates::Body || s.center_distance < 1e-6) return f;
  f.er = unrotate(s.radial, s.cos0, s.sin0);
  f.et = rot90(f.er);
  const double d = std::max(s.center_distance, kMinFrameDistance);
  f.inv_d = 1.0 / d;
  const Vec2 r0 = s.center[0] - s.start.position();
  f.w_offset = cross(r0, s.center_vel[0]) / (d * d);
  return f;
}

// True when a mate within D_M stands nearer to the centre than the robot: the case where an
// exactly symmetric start (robots on a line through the target) has no sideways gradient.
bool blocked(const Config& c, const Scene& s) {
  if (!c.symmetry_break || c.coordinates != Coordinates::Target || s.center_distance < 1e-6) return false;
  const Vec2 p = s.start.position();
  for (int j = 0; j < s.n_mates; ++j) {
    const Vec2& m = s.mate[0][j];
    if ((m - p).norm() < c.cost.d_m && (m - s.center[0]).norm() < s.center_distance) return true;
  }
  return false;
}

}  // namespace

Controls shift(const Controls& u, int nc) {
  Controls out = u;
  for (int c = 0; c + 1 < nc; ++c) set_move(out, c, move(u, c + 1));
  return out;
}

Controls hold(const BodyCmd& m, int nc) {
  Controls out = Controls::Zero();
  for (int c = 0; c < nc; ++c) set_move(out, c, m);
  return out;
}

Solution solve_scene(const Config& c, const Scene& s, double dt, const Controls& start, double* trace) {
  const CostSettings& cs = c.cost;
  const int nc = cs.nc, n = 3 * nc;
  const Frame frame = make_frame(c, s);

  Controls u = Controls::Zero(), gu = Controls::Zero();
  auto project_z = [&](Controls& z) {
    frame.to_u(z, nc, u);
    project(u, nc, s.previous, dt, cs.T, c.limits);
    frame.to_z(u, nc, z);
  };
  auto exact = [&](const Controls& z, Controls& gz) {
    frame.to_u(z, nc, u);
    const double f = cost_and_gradient(cs, s, u, gu);
    gz.setZero();
    frame.gradient_to_z(gu, nc, gz);
    return f;
  };
  auto central = [&](const Controls& z, Controls& gz) {
    Controls zk = z;
    gz.setZero();
    for (int k = 0; k < n; ++k) {
      zk[k] = z[k] + kFdStep;
      frame.to_u(zk, nc, u);
      const double fp = cost(cs, s, u);
      zk[k] = z[k] - kFdStep;
      frame.to_u(zk, nc, u);
      const double fm = cost(cs, s, u);
      zk[k] = z[k];
      gz[k] = (fp - fm) / (2 * kFdStep);
    }
    frame.to_u(z, nc, u);
    return cost(cs, s, u);
  };

  Controls z = Controls::Zero();
  frame.to_z(start, nc, z);
  Controls step0 = Controls::Zero(), step_max = Controls::Zero();
  for (int m = 0; m < nc; ++m) {
    step0[3 * m] = step0[3 * m + 1] = c.rprop.step0_v;
    step0[3 * m + 2] = c.rprop.step0_w;
    step_max[3 * m] = step_max[3 * m + 1] = c.limits.v_max;
    step_max[3 * m + 2] = c.limits.w_max;
  }

  Controls tie = Controls::Zero();
  if (blocked(c, s))
    for (int m = 0; m < nc; ++m) tie[3 * m + 1] = 1.0;  // tangential speed up: to the left

  Solution sol;
  if (c.gradient == Gradient::Exact)
    sol.stats = rprop_minimize(exact, project_z, z, n, step0, step_max, tie, c.rprop, trace);
  else
    sol.stats = rprop_minimize(central, project_z, z, n, step0, step_max, tie, c.rprop, trace);

  frame.to_u(z, nc, sol.u);
  project(sol.u, nc, s.previous, dt, cs.T, c.limits);  // removes the round trip's rounding
  sol.command = move(sol.u, 0);
  cost(cs, s, sol.u, &sol.terms, &sol.trajectory);
  return sol;
}

Solution solve(const Config& c, const Problem& p, const Controls& start, double* trace) {
  Scene s;
  prepare(c, p, s);
  return solve_scene(c, s, p.dt, start, trace);
}

}  // namespace cohort::nmpfc
