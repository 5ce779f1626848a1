#include "components/leader_planner/search_pattern.h"

#include <algorithm>
#include <cmath>

namespace cohort::planner {
namespace {

// An interval [lo, hi] inset by m on both sides, collapsing to its midpoint when too short.
void inset(double lo, double hi, double m, double& a, double& b) {
  if (hi - lo > 2 * m) {
    a = lo + m;
    b = hi - m;
  } else {
    a = b = 0.5 * (lo + hi);
  }
}

}  // namespace

Polyline lawnmower(const LawnmowerSpec& spec, P2 from) {
  const Rect& r = spec.area;
  if (!(r.width() >= 0 && r.height() >= 0)) return {};
  double x0, x1, y0, y1;
  inset(r.min.x, r.max.x, spec.margin.x, x0, x1);
  inset(r.min.y, r.max.y, spec.margin.y, y0, y1);

  // Work in (u, w): u along the lanes, w across them.
  const bool along_x = ((x1 - x0) >= (y1 - y0)) == spec.along_longer;
  double u0 = along_x ? x0 : y0, u1 = along_x ? x1 : y1;
  double w0 = along_x ? y0 : x0, w1 = along_x ? y1 : x1;
  const double fu = along_x ? from.x : from.y;
  const double fw = along_x ? from.y : from.x;

  const double span = w1 - w0;
  const double spacing = std::max(spec.spacing, 1e-3);
  const int lanes = span > 0 ? static_cast<int>(std::ceil(span / spacing - 1e-9)) + 1 : 1;
  const double step = lanes > 1 ? span / (lanes - 1) : 0.0;

  // Begin at the nearer lane edge and the nearer lane end.
  if (std::fabs(fw - w1) < std::fabs(fw - w0)) std::swap(w0, w1);
  if (std::fabs(fu - u1) < std::fabs(fu - u0)) std::swap(u0, u1);
  const double dir = w1 >= w0 ? 1.0 : -1.0;

  Polyline out;
  for (int k = 0; k < lanes; ++k) {
    const double w = w0 + dir * step * k;
    const double a = (k % 2 == 0) ? u0 : u1;
    const double b = (k % 2 == 0) ? u1 : u0;
    const P2 p = along_x ? P2{a, w} : P2{w, a};
    const P2 q = along_x ? P2{b, w} : P2{w, b};
    out.push_back(p);
    if (q.x != p.x || q.y != p.y) out.push_back(q);
  }
  return out;
}

}  // namespace cohort::planner
