#include "components/leader_planner/world_inputs.h"

#include <cmath>
#include <initializer_list>

namespace cohort {

std::vector<planner::BoxObstacle> walls_param(Builder& b, std::optional<planner::Rect>* field) {
  const std::vector<double> walls =
      b.reals("walls")
          .unit("m")
          .range(-1e3, 1e3)
          .doc("walls around the field to keep off: [x_min, y_min, x_max, y_max]; [] = none")
          .def(std::vector<double>{});
  if (walls.empty()) return {};
  if (walls.size() != 4 || !(walls[0] < walls[2]) || !(walls[1] < walls[3])) {
    b.problem("walls",
              "walls must be [] or [x_min, y_min, x_max, y_max] with x_min < x_max and y_min < y_max");
    return {};
  }
  const planner::Rect inside{{walls[0], walls[1]}, {walls[2], walls[3]}};
  if (field) *field = inside;
  return planner::wall_boxes(inside);
}

void add_obstacles(planner::ObstacleMap& map, const msgs::Obstacles* discs, const msgs::Boxes* boxes,
                   Context& ctx, const char* warning) {
  auto finite = [](std::initializer_list<double> v) {
    for (double x : v)
      if (!std::isfinite(x)) return false;
    return true;
  };
  bool bad = false;
  if (discs)
    for (const auto& d : discs->discs) {
      if (!finite({d.center.x, d.center.y, d.radius}) || d.radius < 0) {
        bad = true;
        continue;
      }
      map.add(planner::DiscObstacle{{d.center.x, d.center.y}, d.radius});
    }
  if (boxes)
    for (const auto& x : boxes->boxes) {
      if (!finite({x.center.x, x.center.y, x.size_x, x.size_y, x.theta}) || x.size_x < 0 || x.size_y < 0) {
        bad = true;
        continue;
      }
      map.add(planner::BoxObstacle{{x.center.x, x.center.y}, 0.5 * x.size_x, 0.5 * x.size_y, x.theta});
    }
  if (bad) ctx.warn(warning);
}

}  // namespace cohort
