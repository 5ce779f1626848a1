#include "components/nmpfc/cost.h"

#include <algorithm>
#include <cmath>

#include "components/nmpfc/covariance.h"

namespace cohort::nmpfc {

namespace {

// |x| and its derivative; with eps > 0 the smooth sqrt(x^2 + eps^2) - eps. At a kink the
// derivative is 0, a valid subgradient.
struct AbsValue {
  double value;
  double slope;
};
inline AbsValue abs_of(double x, double eps) {
  if (eps <= 0) return {std::fabs(x), x > 0 ? 1.0 : (x < 0 ? -1.0 : 0.0)};
  const double r = std::sqrt(x * x + eps * eps);
  return {r - eps, x / r};
}

template <bool kGrad>
double evaluate(const CostSettings& c, const Scene& s, const Controls& u, Terms* terms, Trajectory* traj,
                Controls* grad) {
  const int np = c.np, nc = c.nc, n1 = c.n1;
  const double T = c.T, eps = c.smoothing;
  const Weights& w = c.w;
  const bool track = s.mode == CostMode::Track;
  const bool one_sided = c.proximity == Proximity::OneSided;
  const double inv_dm = 1.0 / c.d_m, inv_do = 1.0 / c.d_o;
  const double inv_close = 1.0 / c.d_close, inv_close_o = 1.0 / c.d_close_o, inv_dw = 1.0 / c.d_wall;

  // Per-step quantities kept for the reverse pass.
  std::array<Vec2, kMaxHorizon + 1> vel, gp, gv;
  std::array<double, kMaxHorizon + 1> cth, sth, gth;

  // cos/sin of each move's turn over one step, so the heading advances by rotation.
  std::array<double, kMaxControls> cturn, sturn;
  for (int m = 0; m < nc; ++m) {
    cturn[m] = std::cos(T * u[3 * m + 2]);
    sturn[m] = std::sin(T * u[3 * m + 2]);
  }

  Terms t;
  double ch = s.cos0, sh = s.sin0, th = s.start.theta;
  Vec2 p = s.start.position();
  if (traj) (*traj)[0] = s.start;
  for (int i = 1; i <= np; ++i) {
    const int m = std::min(i - 1, nc - 1);
    // Eq. 3-4: turn first, then move along the new heading.
    const double nch = ch * cturn[m] - sh * sturn[m];
    sh = sh * cturn[m] + ch * sturn[m];
    ch = nch;
    th += T * u[3 * m + 2];
    vel[i] = Vec2(ch * u[3 * m] - sh * u[3 * m + 1], sh * u[3 * m] + ch * u[3 * m + 1]);
    p += T * vel[i];
    if (traj) (*traj)[i] = Pose{p.x(), p.y(), th};
    if constexpr (kGrad) {
      cth[i] = ch;
      sth[i] = sh;
      gp[i].setZero();
      gv[i].setZero();
      gth[i] = 0;
    }
    if (i < n1) continue;

    Vec2 g = Vec2::Zero();           // d cost_i / d p_i
    const Vec2 r = s.center[i] - p;  // eq. 10 (eq. 13 reversed in Follow)
    const double d2 = r.squaredNorm();
    const double d = std::sqrt(d2);
    const bool has_dir = d > 1e-12;

    // (18b)/(19a): |D_val - d|.
    {
      const AbsValue a = abs_of(c.d_val - d, eps);
      t.distance += w.l0 * a.value;
      if (kGrad && has_dir) g += (w.l0 * a.slope / d) * r;
      // The target's close zone: close (1 - d / d_close_t), reported with (18b).
      if (track && d < c.d_close_t && w.close > 0) {
        t.distance += w.close * (1.0 - d / c.d_close_t);
        if (kGrad && has_dir) g += (w.close / (c.d_close_t * d)) * r;
      }
    }
    // (18c)/(19b): |delta(theta, bearing)|, the wrapped angle from the line of sight to the
    // heading, computed as one atan2 so it is wrapped by construction.
    {
      const bool predicted = c.facing == Facing::Predicted;
      const double hc = predicted ? ch : s.cos0, hs = predicted ? sh : s.sin0;
      const double delta = has_dir ? std::atan2(r.x() * hs - r.y() * hc, r.x() * hc + r.y() * hs) : 0.0;
      const AbsValue a = abs_of(delta, eps);
      t.facing += w.l1 * a.value;
      if constexpr (kGrad) {
        if (predicted) gth[i] += w.l1 * a.slope;
        if (has_dir) g += (w.l1 * a.slope / d2) * rot90(r);
      }
    }
    // (18d)/(19c): |P_val + u . V~|, u from robot to target (18d, eq. 11) or from leader to
    // robot (19c, eq. 13).
    if (s.moving[i] > 0 && has_dir) {
      const Vec2 ud = track ? Vec2(r / d) : Vec2(-r / d);
      const double dot = ud.dot(s.center_dir[i]);
      const AbsValue a = abs_of(c.p_val + dot, eps);
      const double k = w.l2 * s.moving[i];
      t.position += k * a.value;
      if constexpr (kGrad) {
        const Vec2 ddot = (s.center_dir[i] - dot * ud) / d;  // d dot / d(robot - centre) direction
        g += (track ? -k * a.slope : k * a.slope) * ddot;
      }
      // The way-round push (side.h), reported with (19c): -side D_val (angle round the leader from
      // where the robot is at k); d angle / dp = rot90(p - centre) / d^2.
      if (s.side != 0 && w.side > 0) {
        const Vec2 e = -r, e0 = s.start.position() - s.center[0];
        const double kp = -w.side * c.d_val * s.side * s.moving[i];
        t.position += kp * std::atan2(cross(e0, e), e0.dot(e));
        if constexpr (kGrad) g += (kp / d2) * rot90(e);
      }
    }
    // Spread: |mean unit bearing from the target|^2; d/dp = 2 (I - b b^T) sum / d, b = -r / d.
    // It fades in as (18d) fades out: around a moving ball P_val places the robots.
    if (s.spread && has_dir && s.moving[i] < 1) {
      const Vec2 b = -r / d;
      const Vec2 sum = b + s.mates_bearings[i];
      const double k = w.spread * s.spread_scale * (1.0 - s.moving[i]);
      t.spread += k * sum.squaredNorm();
      if constexpr (kGrad) g += (2.0 * k / d) * (sum - b.dot(sum) * b);
    }
    // (18a): lambda_a det(Sigma_merged) = lambda_a / det(I_own + I_mates).
    if (s.covariance) {
      // Bearings: eq. 17 at D_val along the line of sight, rv = (D_val / d) r. Outside: at d, held
      // at D_val inside it.
      const bool bearings = c.uncertainty == Uncertainty::Bearings && has_dir;
      const double to_dval = bearings ? c.d_val / d : 1.0;
      const Vec2 rv = to_dval * r;
      const double d_min = uncertainty_min_distance(c);
      const Mat2 own = world_information(rv, c.k1, c.k2, d_min);
      double omega = 1.0;
      Mat2 M;
      if (c.merge == Merge::Information) {
        M = own + s.mates_info[i];
      } else {
        omega = det2(s.mates_info[i]) > 0 ? intersection_weight(own, s.mates_info[i]) : 1.0;
        M = omega * own + (1.0 - omega) * s.mates_info[i];
      }
      const double q = det2(M);
      if (q > 0) {
        const double wa = w.a * s.cov_scale;
        t.covariance += wa / q;
        // d(1/q)/dp = -q^-2 dq/dp = +q^-2 dq/dr; at the optimal omega its own derivative drops out.
        if constexpr (kGrad) {
          Vec2 gq = information_trace_gradient(rv, adjugate(M), c.k1, c.k2, d_min);
          // d rv / dr = (D_val / d)(I - r r^T / d^2): only the part across the line of sight.
          if (bearings) gq = to_dval * (gq - (gq.dot(r) / d2) * r);
          g += (wa * omega / (q * q)) * gq;
        }
      }
    }
    // (18e)/(19d): mates; (18f)/(19e): obstacles, by the distance to the disc's (box's, wall's) edge.
    // Each is lambda max(1 - d/D, 0) (or the printed |1 - d/D|) plus the close zone.
    // Each adds k times its term (k = 1 but for discs behind the robot, below) and returns the
    // unweighted value.
    auto proximity = [&](const Vec2& e, double dist, double lambda, double inv_d, double inv_close,
                         double& term, double k = 1.0) {
      double value = 0, slope = 0;  // unweighted term, and d (k term) / d dist
      const double h = 1.0 - dist * inv_d;
      if (one_sided) {
        if (h > 0) {
          value += lambda * h;
          term += k * lambda * h;
          slope -= k * lambda * inv_d;
        }
      } else {
        const AbsValue a = abs_of(h, eps);
        value += lambda * a.value;
        term += k * lambda * a.value;
        slope -= k * lambda * a.slope * inv_d;
      }
      const double hc = 1.0 - dist * inv_close;
      if (hc > 0 && w.close > 0) {
        value += w.close * hc;
        term += k * w.close * hc;
        slope -= k * w.close * inv_close;
      }
      const double n = e.norm();
      if (kGrad && n > 0) g += (slope / n) * e;
      return value;
    };
    for (int j = 0; j < s.n_mates; ++j) {
      const Vec2 e = p - s.mate[i][j];  // eq. 13
      proximity(e, e.norm(), w.l3, inv_dm, inv_close, t.mates);
    }
    // Discs. In Track mode around a still target a disc behind the robot, seen from the target,
    // fades: behind = |o - c| - r_o - d is how far the disc's near edge lies beyond the robot, and
    // the weight falls from 1 at behind <= 0 to 1 - fade at d_behind_o.
    const double fade = track && c.d_behind_o > 0 && has_dir ? 1.0 - s.moving[i] : 0.0;
    for (int l = 0; l < s.n_obstacles; ++l) {
      const Vec2 e = p - vec(s.obstacle[l].center);  // eq. 14
      double k = 1.0, dk = 0;                        // weight and d weight / d behind
      if (fade > 0) {
        const double behind = (vec(s.obstacle[l].center) - s.center[i]).norm() - s.obstacle[l].radius - d;
        const double q = behind / c.d_behind_o;
        if (q >= 1) {
          k = 1.0 - fade;
        } else if (q > 0) {
          k = 1.0 - fade * q;
          dk = -fade / c.d_behind_o;
        }
      }
      const double value =
          proximity(e, e.norm() - s.obstacle[l].radius, w.l4, inv_do, inv_close_o, t.obstacles, k);
      if (kGrad && dk != 0) g += (value * dk / d) * r;  // d behind / dp = r / d
    }
    // Boxes and walls the same way, by the distance to their edge (boundary.h).
    for (int l = 0; l < s.n_boxes; ++l) {
      const EdgeDistance e = box_distance(s.box[l], p);
      proximity(e.gradient, e.distance, w.l4, inv_do, inv_close_o, t.obstacles);
    }
    for (int l = 0; l < s.n_walls; ++l) {
      const EdgeDistance e = wall_distance(s.wall[l], p);
      proximity(e.gradient, e.distance, w.l4, inv_dw, inv_close_o, t.obstacles);
    }
    // Rest: velocity relative to the centre, 1-norm along and across the line of sight at k.
    // Following a moving leader, (19c) places the robot around it and the rest term fades with
    // the leader's speed: its exact penalty would otherwise hold a follower anywhere within ~12
    // degrees of the (19c) maximum (behind the leader for P_val < 1), where the sideways pull of
    // (19c) is weaker than it (components/nmpfc/README.md, decision 9).
    const double rest = track ? w.rest : w.rest * (1.0 - s.moving[i]);
    if (rest > 0) {
      const Vec2 rel = vel[i] - s.rest_vel[i];
      const AbsValue ar = abs_of(s.radial.dot(rel), eps);
      const AbsValue at = abs_of(s.tangential.dot(rel), eps);
      t.rest += rest * (ar.value + at.value);
      if constexpr (kGrad) gv[i] = rest * (ar.slope * s.radial + at.slope * s.tangential);
    }
    if constexpr (kGrad) gp[i] = g;
  }

  // (18g)/(19f): 1-norm of the change of each move.
  if constexpr (kGrad) grad->setZero();
  for (int m = 0; m < nc; ++m) {
    const double prev[3] = {s.previous.v, s.previous.vn, s.previous.w};
    for (int k = 0; k < 3; ++k) {
      const double before = m == 0 ? prev[k] : u[3 * (m - 1) + k];
      const AbsValue a = abs_of(u[3 * m + k] - before, eps);
      t.effort += w.l5 * a.value;
      if constexpr (kGrad) {
        (*grad)[3 * m + k] += w.l5 * a.slope;
        if (m > 0) (*grad)[3 * (m - 1) + k] -= w.l5 * a.slope;
      }
    }
  }

  // Reverse pass: p_i = p_{i-1} + T R(theta_i) b_m, theta_i = theta_{i-1} + T w_m.
  if constexpr (kGrad) {
    Vec2 pbar = Vec2::Zero();
    double thbar = 0;
    for (int i = np; i >= 1; --i) {
      const int m = std::min(i - 1, nc - 1);
      pbar += gp[i];
      const Vec2 vbar = T * pbar + gv[i];
      (*grad)[3 * m] += cth[i] * vbar.x() + sth[i] * vbar.y();
      (*grad)[3 * m + 1] += -sth[i] * vbar.x() + cth[i] * vbar.y();
      thbar += gth[i] + vbar.dot(rot90(vel[i]));
      (*grad)[3 * m + 2] += T * thbar;
    }
  }

  t.total = t.covariance + t.spread + t.distance + t.facing + t.position + t.mates + t.obstacles + t.effort +
            t.rest;
  if (terms) *terms = t;
  return t.total;
}

}  // namespace

double cost(const CostSettings& c, const Scene& s, const Controls& u, Terms* terms, Trajectory* trajectory) {
  return evaluate<false>(c, s, u, terms, trajectory, nullptr);
}

double cost_and_gradient(const CostSettings& c, const Scene& s, const Controls& u, Controls& gradient,
                         Terms* terms) {
  return evaluate<true>(c, s, u, terms, nullptr, &gradient);
}

}  // namespace cohort::nmpfc
