#include "components/vision/line_of_sight.h"

#include <algorithm>

#include "components/geometry/shapes.h"

namespace cohort::vision {
namespace {

geom::Shape shape_of(const Blocker& k) {
  return k.box ? geom::Shape::box(k.x, k.y, k.sx, k.sy, k.theta) : geom::Shape::disc(k.x, k.y, k.sx);
}

}  // namespace

bool crosses(double ax, double ay, double bx, double by, const Blocker& k) {
  return geom::intersects(geom::Shape::segment(ax, ay, bx, by), shape_of(k));
}

bool blocked(double ax, double ay, double bx, double by, const std::vector<Blocker>& blockers) {
  return std::any_of(blockers.begin(), blockers.end(),
                     [&](const Blocker& k) { return crosses(ax, ay, bx, by, k); });
}

}  // namespace cohort::vision
