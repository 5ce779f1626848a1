#include "components/nmpfc/limits.h"

#include <algorithm>
#include <cmath>

namespace cohort::nmpfc {

BodyCmd clamp_speed(const BodyCmd& u, const Limits& l) {
  BodyCmd out = u;
  const double s = std::hypot(u.v, u.vn);
  if (s > l.v_max) {
    const double k = l.v_max / s;
    out.v *= k;
    out.vn *= k;
  }
  out.w = std::clamp(u.w, -l.w_max, l.w_max);
  return out;
}

BodyCmd clamp_command(const BodyCmd& u, const BodyCmd& from, double dt, const Limits& l) {
  BodyCmd out = u;
  const double dv = u.v - from.v, dn = u.vn - from.vn;
  const double step = std::hypot(dv, dn), most = l.a_max * dt;
  if (step > most) {
    const double k = most / step;
    out.v = from.v + k * dv;
    out.vn = from.vn + k * dn;
  }
  const double turn = l.alpha_max * dt;
  out.w = std::clamp(u.w, from.w - turn, from.w + turn);
  return clamp_speed(out, l);
}

void project(Controls& u, int nc, const BodyCmd& previous, double dt, double T, const Limits& l) {
  BodyCmd before = previous;
  for (int c = 0; c < nc; ++c) {
    const BodyCmd m = clamp_command(move(u, c), before, c == 0 ? dt : T, l);
    set_move(u, c, m);
    before = m;
  }
}

BodyCmd stop_command(const BodyCmd& previous, double dt, const Limits& l) {
  return clamp_command(BodyCmd{}, clamp_speed(previous, l), dt, l);
}

bool within_limits(const BodyCmd& u, const BodyCmd& from, double dt, const Limits& l, double tol) {
  const double k = 1.0 + tol;
  if (!(std::hypot(u.v, u.vn) <= l.v_max * k + tol) || !(std::fabs(u.w) <= l.w_max * k + tol)) return false;
  if (!(std::hypot(u.v - from.v, u.vn - from.vn) <= l.a_max * dt * k + tol)) return false;
  return std::fabs(u.w - from.w) <= l.alpha_max * dt * k + tol;
}

}  // namespace cohort::nmpfc
