#include "components/geometry/shapes.h"

#include <ccd/ccd.h>

#include <algorithm>
#include <cmath>

namespace cohort::geom {
namespace {

// Half height of the slab every shape is extruded into [m]. Much larger than any planar
// overlap, so the least penetration is never through the top or the bottom.
constexpr double kHalfHeight = 5.0;

void support(const void* obj, const ccd_vec3_t* dir, ccd_vec3_t* out) {
  const Shape& s = *static_cast<const Shape*>(obj);
  const double dx = ccdVec3X(dir);
  const double dy = ccdVec3Y(dir);
  const double z = ccdVec3Z(dir) >= 0 ? kHalfHeight : -kHalfHeight;
  double px = s.x;
  double py = s.y;
  switch (s.kind) {
    case Shape::Kind::Disc: {
      const double n = std::hypot(dx, dy);
      if (n > 0) {
        px += s.a * dx / n;
        py += s.a * dy / n;
      }
      break;
    }
    case Shape::Kind::Box: {
      const double c = std::cos(s.theta);
      const double sn = std::sin(s.theta);
      const double lx = c * dx + sn * dy;  // direction in the box's own frame
      const double ly = -sn * dx + c * dy;
      const double ex = lx >= 0 ? s.a : -s.a;
      const double ey = ly >= 0 ? s.b : -s.b;
      px += c * ex - sn * ey;
      py += sn * ex + c * ey;
      break;
    }
    case Shape::Kind::Segment:
      if (dx * (s.a - s.x) + dy * (s.b - s.y) > 0) {
        px = s.a;
        py = s.b;
      }
      break;
  }
  ccdVec3Set(out, px, py, z);
}

void center(const void* obj, ccd_vec3_t* out) {
  const Shape& s = *static_cast<const Shape*>(obj);
  ccdVec3Set(out, s.cx(), s.cy(), 0);
}

ccd_t make_ccd() {
  ccd_t c;
  CCD_INIT(&c);
  c.support1 = support;
  c.support2 = support;
  c.center1 = center;
  c.center2 = center;
  c.max_iterations = 100;
  c.mpr_tolerance = 1e-7;
  return c;
}

const ccd_t& ccd() {
  static const ccd_t c = make_ccd();
  return c;
}

}  // namespace

Shape Shape::disc(double cx, double cy, double radius) {
  Shape s;
  s.kind = Kind::Disc;
  s.x = cx;
  s.y = cy;
  s.a = radius;
  return s;
}

Shape Shape::box(double cx, double cy, double sx, double sy, double theta) {
  Shape s;
  s.kind = Kind::Box;
  s.x = cx;
  s.y = cy;
  s.a = 0.5 * sx;
  s.b = 0.5 * sy;
  s.theta = theta;
  return s;
}

Shape Shape::segment(double ax, double ay, double bx, double by) {
  Shape s;
  s.kind = Kind::Segment;
  s.x = ax;
  s.y = ay;
  s.a = bx;
  s.b = by;
  return s;
}

double Shape::cx() const {
  return kind == Kind::Segment ? 0.5 * (x + a) : x;
}
double Shape::cy() const {
  return kind == Kind::Segment ? 0.5 * (y + b) : y;
}

double Shape::bounding_radius() const {
  switch (kind) {
    case Kind::Disc: return a;
    case Kind::Box: return std::hypot(a, b);
    case Kind::Segment: return 0.5 * std::hypot(a - x, b - y);
  }
  return 0;
}

double Shape::half_extent_x() const {
  switch (kind) {
    case Kind::Disc: return a;
    case Kind::Box: return std::abs(std::cos(theta)) * a + std::abs(std::sin(theta)) * b;
    case Kind::Segment: return 0.5 * std::abs(a - x);
  }
  return 0;
}

double Shape::half_extent_y() const {
  switch (kind) {
    case Kind::Disc: return a;
    case Kind::Box: return std::abs(std::sin(theta)) * a + std::abs(std::cos(theta)) * b;
    case Kind::Segment: return 0.5 * std::abs(b - y);
  }
  return 0;
}

bool may_touch(const Shape& a, const Shape& b) {
  return std::abs(a.cx() - b.cx()) <= a.half_extent_x() + b.half_extent_x() &&
         std::abs(a.cy() - b.cy()) <= a.half_extent_y() + b.half_extent_y();
}

bool intersects(const Shape& a, const Shape& b) {
  if (!may_touch(a, b)) return false;
  return ccdMPRIntersect(&a, &b, &ccd()) != 0;
}

namespace {

// Disc b against disc a: exact.
std::optional<Contact> disc_disc(const Shape& a, const Shape& b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double d2 = dx * dx + dy * dy, r = a.a + b.a;
  if (d2 > r * r) return std::nullopt;
  const double d = std::sqrt(d2);
  Contact c;
  c.depth = r - d;
  if (d > 0)
    c.nx = dx / d, c.ny = dy / d;
  else
    c.nx = 1, c.ny = 0;
  c.px = a.x + c.nx * (a.a - 0.5 * c.depth);
  c.py = a.y + c.ny * (a.a - 0.5 * c.depth);
  return c;
}

// Disc d against box: exact least translation, also when the disc's centre is inside the box
// (libccd's MPR follows the line between the centres, which for a disc near the end of a long wall
// leaves through the wall's far end). `flip` turns the normal round (disc first).
std::optional<Contact> box_disc(const Shape& box, const Shape& d, bool flip) {
  const double c = std::cos(box.theta), s = std::sin(box.theta);
  const double rx = d.x - box.x, ry = d.y - box.y;
  const double lx = c * rx + s * ry, ly = -s * rx + c * ry;  // disc centre in the box frame
  const double qx = std::clamp(lx, -box.a, box.a), qy = std::clamp(ly, -box.b, box.b);
  double nx, ny, depth;
  if (qx != lx || qy != ly) {  // centre outside: towards the closest point
    const double ex = lx - qx, ey = ly - qy;
    const double dist = std::sqrt(ex * ex + ey * ey);
    if (dist > d.a) return std::nullopt;
    nx = ex / dist, ny = ey / dist, depth = d.a - dist;
  } else if (box.a - std::abs(lx) < box.b - std::abs(ly)) {  // inside: out through the nearest face
    nx = lx >= 0 ? 1 : -1, ny = 0, depth = d.a + box.a - std::abs(lx);
  } else {
    nx = 0, ny = ly >= 0 ? 1 : -1, depth = d.a + box.b - std::abs(ly);
  }
  Contact k;
  k.depth = depth;
  k.nx = c * nx - s * ny;
  k.ny = s * nx + c * ny;
  k.px = d.x - k.nx * (d.a - 0.5 * depth);
  k.py = d.y - k.ny * (d.a - 0.5 * depth);
  if (flip) k.nx = -k.nx, k.ny = -k.ny;
  return k;
}

}  // namespace

std::optional<Contact> penetration(const Shape& a, const Shape& b) {
  if (!may_touch(a, b)) return std::nullopt;
  using K = Shape::Kind;
  if (a.kind == K::Disc && b.kind == K::Disc) return disc_disc(a, b);
  if (a.kind == K::Box && b.kind == K::Disc) return box_disc(a, b, false);
  if (a.kind == K::Disc && b.kind == K::Box) return box_disc(b, a, true);
  ccd_real_t depth = 0;
  ccd_vec3_t dir;
  ccd_vec3_t pos;
  if (ccdMPRPenetration(&a, &b, &ccd(), &depth, &dir, &pos) != 0) return std::nullopt;
  Contact c;
  c.depth = depth;
  const double n = std::hypot(ccdVec3X(&dir), ccdVec3Y(&dir));
  if (n > 0) {
    c.nx = ccdVec3X(&dir) / n;
    c.ny = ccdVec3Y(&dir) / n;
  } else {  // coincident centres: any sideways direction separates them
    c.nx = 1;
    c.ny = 0;
  }
  c.px = ccdVec3X(&pos);
  c.py = ccdVec3Y(&pos);
  return c;
}

}  // namespace cohort::geom
