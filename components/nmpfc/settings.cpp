#include "components/nmpfc/settings.h"

#include <cmath>

namespace cohort::nmpfc {

namespace {
bool positive(double x) {
  return std::isfinite(x) && x > 0;
}
bool non_negative(double x) {
  return std::isfinite(x) && x >= 0;
}
}  // namespace

std::string validate(const Config& c) {
  const CostSettings& s = c.cost;
  const Weights& w = s.w;
  for (double x : {w.a, w.l0, w.l1, w.l2, w.l3, w.l4, w.l5, w.rest, w.close, w.spread})
    if (!non_negative(x)) return "cost weights must be finite and >= 0";
  if (s.np < 1 || s.np > kMaxHorizon) return "np must be in [1, 7]";
  if (s.n1 < 1 || s.n1 > s.np) return "n1 must be in [1, np]";
  if (s.nc < 1 || s.nc > s.np) return "nc must be in [1, np]";
  if (!positive(s.T)) return "the prediction step T must be > 0";
  if (!positive(s.d_m) || !positive(s.d_o)) return "d_m and d_o must be > 0";
  if (!non_negative(s.d_val)) return "d_val must be >= 0";
  if (!positive(s.d_close) || !positive(s.d_close_o)) return "d_close and d_close_o must be > 0";
  if (!positive(s.d_wall)) return "d_wall must be > 0";
  if (!non_negative(s.d_close_t)) return "d_close_t must be >= 0";
  if (!non_negative(s.d_behind_o)) return "d_behind_o must be >= 0";
  if (!(s.p_val >= -1 && s.p_val <= 1)) return "p_val must be in [-1, 1]";
  if (!positive(s.k1) || !positive(s.k2)) return "k1 and k2 must be > 0";
  if (!non_negative(s.b_fc) || s.b_fc > 1) return "b_fc must be in [0, 1]";
  if (!non_negative(s.still_speed) || !(s.moving_speed >= s.still_speed) || !std::isfinite(s.moving_speed))
    return "still_speed and moving_speed must be finite with 0 <= still_speed <= moving_speed";
  if (!positive(s.cov_min_distance) || !non_negative(s.smoothing))
    return "cov_min_distance must be > 0 and smoothing >= 0";
  const Limits& l = c.limits;
  if (!positive(l.v_max) || !positive(l.w_max) || !positive(l.a_max) || !positive(l.alpha_max))
    return "v_max, w_max, a_max and alpha_max must be > 0";
  const RpropParams& r = c.rprop;
  if (r.iterations < 0) return "iterations must be >= 0";
  if (!(r.eta_plus > 1) || !(r.eta_minus > 0 && r.eta_minus < 1))
    return "eta_plus must be > 1, eta_minus in (0, 1)";
  if (!positive(r.step0_v) || !positive(r.step0_w) || !positive(r.step_min) || !non_negative(r.tol))
    return "RPROP steps must be > 0";
  return "";
}

}  // namespace cohort::nmpfc
