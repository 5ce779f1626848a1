#include "components/nmpfc/boundary.h"

#include <algorithm>
#include <cmath>

namespace cohort::nmpfc {

BoxObstacle make_box(const Vec2& center, double size_x, double size_y, double yaw) {
  BoxObstacle b;
  b.center = center;
  b.half_x = 0.5 * size_x;
  b.half_y = 0.5 * size_y;
  b.cos_yaw = std::cos(yaw);
  b.sin_yaw = std::sin(yaw);
  return b;
}

EdgeDistance box_distance(const BoxObstacle& box, const Vec2& p) {
  const Vec2 q = unrotate(p - box.center, box.cos_yaw, box.sin_yaw);  // in the box's frame
  const double sx = q.x() > 0 ? 1.0 : (q.x() < 0 ? -1.0 : 0.0);
  const double sy = q.y() > 0 ? 1.0 : (q.y() < 0 ? -1.0 : 0.0);
  const double dx = std::fabs(q.x()) - box.half_x, dy = std::fabs(q.y()) - box.half_y;
  EdgeDistance out;
  Vec2 g = Vec2::Zero();
  if (dx > 0 || dy > 0) {  // outside: to the nearest point of the rectangle (a side or a corner)
    const double ox = std::max(dx, 0.0), oy = std::max(dy, 0.0);
    out.distance = std::hypot(ox, oy);
    g = Vec2(sx * ox, sy * oy) / out.distance;
  } else if (dx >= dy) {  // inside, nearest to a side across x
    out.distance = dx;
    g = Vec2(sx, 0);
  } else {
    out.distance = dy;
    g = Vec2(0, sy);
  }
  out.gradient = rotate(g, box.cos_yaw, box.sin_yaw);
  return out;
}

EdgeDistance wall_distance(const Wall& wall, const Vec2& p) {
  return EdgeDistance{wall.normal.dot(p) - wall.offset, wall.normal};
}

std::array<Wall, 4> field_walls(double x_min, double y_min, double x_max, double y_max) {
  return {Wall{Vec2(1, 0), x_min}, Wall{Vec2(-1, 0), -x_max}, Wall{Vec2(0, 1), y_min},
          Wall{Vec2(0, -1), -y_max}};
}

}  // namespace cohort::nmpfc
