#include "components/vision/line_of_sight.h"

#include <ccd/ccd.h>

#include <algorithm>
#include <cmath>

namespace cohort::vision {
namespace {

// Shapes are extruded into slabs of the same height: libccd is 3D.
constexpr double kHalfHeight = 1.0;

struct Seg {
  double ax, ay, bx, by;
};

double zsign(const ccd_vec3_t* d) {
  return ccdVec3Z(d) >= 0 ? kHalfHeight : -kHalfHeight;
}

void seg_support(const void* obj, const ccd_vec3_t* d, ccd_vec3_t* out) {
  const Seg& s = *static_cast<const Seg*>(obj);
  const bool b = ccdVec3X(d) * (s.bx - s.ax) + ccdVec3Y(d) * (s.by - s.ay) > 0;
  ccdVec3Set(out, b ? s.bx : s.ax, b ? s.by : s.ay, zsign(d));
}

void blocker_support(const void* obj, const ccd_vec3_t* d, ccd_vec3_t* out) {
  const Blocker& k = *static_cast<const Blocker*>(obj);
  const double dx = ccdVec3X(d), dy = ccdVec3Y(d);
  double px = k.x, py = k.y;
  if (!k.box) {
    const double n = std::sqrt(dx * dx + dy * dy);
    if (n > 0) px += k.sx * dx / n, py += k.sx * dy / n;
  } else {
    const double c = std::cos(k.theta), s = std::sin(k.theta);
    const double ex = (c * dx + s * dy) >= 0 ? 0.5 * k.sx : -0.5 * k.sx;
    const double ey = (-s * dx + c * dy) >= 0 ? 0.5 * k.sy : -0.5 * k.sy;
    px += c * ex - s * ey;
    py += s * ex + c * ey;
  }
  ccdVec3Set(out, px, py, zsign(d));
}

ccd_t make_ccd() {
  ccd_t c;
  CCD_INIT(&c);
  c.support1 = seg_support;
  c.support2 = blocker_support;
  c.max_iterations = 100;
  return c;
}

}  // namespace

bool crosses(double ax, double ay, double bx, double by, const Blocker& k) {
  // Bounding test: the blocker's circumscribed circle against the segment's bounding box.
  const double r = k.box ? 0.5 * std::hypot(k.sx, k.sy) : k.sx;
  if (k.x + r < std::min(ax, bx) || k.x - r > std::max(ax, bx) || k.y + r < std::min(ay, by) ||
      k.y - r > std::max(ay, by))
    return false;
  static const ccd_t ccd = make_ccd();
  const Seg s{ax, ay, bx, by};
  return ccdGJKIntersect(&s, &k, &ccd) != 0;
}

bool blocked(double ax, double ay, double bx, double by, const std::vector<Blocker>& blockers) {
  return std::any_of(blockers.begin(), blockers.end(),
                     [&](const Blocker& k) { return crosses(ax, ay, bx, by, k); });
}

}  // namespace cohort::vision
