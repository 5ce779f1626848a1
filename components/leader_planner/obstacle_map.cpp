#include "components/leader_planner/obstacle_map.h"

#include <ccd/ccd.h>

#include <cmath>

namespace cohort::planner {
namespace {

constexpr double kHalfHeight = 0.5;  // extrusion of every planar shape [m]

// Planar direction of d normalised, or zero when d is (almost) vertical.
void planar_unit(const ccd_vec3_t* d, double& ux, double& uy) {
  const double n = std::hypot(ccdVec3X(d), ccdVec3Y(d));
  if (n > 1e-12) {
    ux = ccdVec3X(d) / n;
    uy = ccdVec3Y(d) / n;
  } else {
    ux = uy = 0;
  }
}

double z_extent(const ccd_vec3_t* d) {
  return ccdVec3Z(d) >= 0 ? kHalfHeight : -kHalfHeight;
}

// The swept footprint: segment a-b grown by radius r.
struct Stadium {
  P2 a, b;
  double r;
};

void stadium_support(const void* obj, const ccd_vec3_t* d, ccd_vec3_t* out) {
  const auto* s = static_cast<const Stadium*>(obj);
  const P2 e = (ccdVec3X(d) * (s->b.x - s->a.x) + ccdVec3Y(d) * (s->b.y - s->a.y)) >= 0 ? s->b : s->a;
  double ux, uy;
  planar_unit(d, ux, uy);
  ccdVec3Set(out, e.x + s->r * ux, e.y + s->r * uy, z_extent(d));
}

void stadium_center(const void* obj, ccd_vec3_t* c) {
  const auto* s = static_cast<const Stadium*>(obj);
  ccdVec3Set(c, 0.5 * (s->a.x + s->b.x), 0.5 * (s->a.y + s->b.y), 0);
}

void disc_support(const void* obj, const ccd_vec3_t* d, ccd_vec3_t* out) {
  const auto* c = static_cast<const DiscObstacle*>(obj);
  double ux, uy;
  planar_unit(d, ux, uy);
  ccdVec3Set(out, c->center.x + c->radius * ux, c->center.y + c->radius * uy, z_extent(d));
}

void disc_center(const void* obj, ccd_vec3_t* c) {
  const auto* o = static_cast<const DiscObstacle*>(obj);
  ccdVec3Set(c, o->center.x, o->center.y, 0);
}

void box_support(const void* obj, const ccd_vec3_t* d, ccd_vec3_t* out) {
  const auto* b = static_cast<const BoxObstacle*>(obj);
  const double cy = std::cos(b->yaw), sy = std::sin(b->yaw);
  const double du = ccdVec3X(d) * cy + ccdVec3Y(d) * sy;   // along the box x axis
  const double dv = -ccdVec3X(d) * sy + ccdVec3Y(d) * cy;  // along the box y axis
  const double u = du >= 0 ? b->half_x : -b->half_x;
  const double v = dv >= 0 ? b->half_y : -b->half_y;
  ccdVec3Set(out, b->center.x + u * cy - v * sy, b->center.y + u * sy + v * cy, z_extent(d));
}

void box_center(const void* obj, ccd_vec3_t* c) {
  const auto* o = static_cast<const BoxObstacle*>(obj);
  ccdVec3Set(c, o->center.x, o->center.y, 0);
}

template <class Obstacle>
bool intersects(const Stadium& s, const Obstacle& o, ccd_support_fn support, ccd_center_fn center) {
  ccd_t ccd;
  CCD_INIT(&ccd);
  ccd.support1 = stadium_support;
  ccd.center1 = stadium_center;
  ccd.support2 = support;
  ccd.center2 = center;
  ccd.max_iterations = 200;
  ccd.mpr_tolerance = 1e-9;
  return ccdMPRIntersect(&s, &o, &ccd) != 0;
}

}  // namespace

std::vector<BoxObstacle> wall_boxes(const Rect& f, double t) {
  const P2 c = 0.5 * (f.min + f.max);
  const double hx = 0.5 * f.width() + t, hy = 0.5 * f.height() + t;  // long enough to close the corners
  return {{{c.x, f.min.y - 0.5 * t}, hx, 0.5 * t, 0.0},
          {{c.x, f.max.y + 0.5 * t}, hx, 0.5 * t, 0.0},
          {{f.min.x - 0.5 * t, c.y}, 0.5 * t, hy, 0.0},
          {{f.max.x + 0.5 * t, c.y}, 0.5 * t, hy, 0.0}};
}

bool ObstacleMap::segment_free(P2 a, P2 b) const {
  const Stadium s{a, b, footprint_};
  for (const auto& d : discs_) {
    if (segment_distance(d.center, a, b) > footprint_ + d.radius) continue;
    ++narrow_checks_;
    if (intersects(s, d, disc_support, disc_center)) return false;
  }
  for (const auto& x : boxes_) {
    if (segment_distance(x.center, a, b) > footprint_ + std::hypot(x.half_x, x.half_y)) continue;
    ++narrow_checks_;
    if (intersects(s, x, box_support, box_center)) return false;
  }
  return true;
}

bool ObstacleMap::polyline_free(const Polyline& p) const {
  if (p.size() == 1) return point_free(p[0]);
  for (std::size_t i = 1; i < p.size(); ++i)
    if (!segment_free(p[i - 1], p[i])) return false;
  return true;
}

bool ObstacleMap::nearest_free(P2 p, double step, double max_radius, P2& out) const {
  if (point_free(p)) {
    out = p;
    return true;
  }
  constexpr int kDirections = 16;
  const double kPi = std::acos(-1.0);
  for (double r = step; r <= max_radius + 1e-9; r += step) {
    for (int k = 0; k < kDirections; ++k) {
      const double a = 2 * kPi * k / kDirections;
      const P2 q{p.x + r * std::cos(a), p.y + r * std::sin(a)};
      if (point_free(q)) {
        out = q;
        return true;
      }
    }
  }
  return false;
}

}  // namespace cohort::planner
