#include "components/leader_planner/world_inputs.h"

namespace cohort {

std::vector<planner::BoxObstacle> walls_param(Builder& b, std::optional<planner::Rect>* field) {
  const std::optional<msgs::Field> f = msgs::walls_param(b);
  if (!f) return {};
  const planner::Rect inside{{f->x_min, f->y_min}, {f->x_max, f->y_max}};
  if (field) *field = inside;
  return planner::wall_boxes(inside);
}

planner::BoxObstacle box_obstacle(const msgs::Box& b) {
  return {{b.center.x, b.center.y}, 0.5 * b.size_x, 0.5 * b.size_y, b.theta};
}

void add_obstacles(planner::ObstacleMap& map, const msgs::Obstacles* discs, const msgs::Boxes* boxes,
                   Context& ctx, const char* warning) {
  const msgs::UsableObstacles o = msgs::usable_obstacles(discs, boxes, ctx, warning);
  for (const msgs::Disc& d : o.discs) map.add(planner::DiscObstacle{{d.center.x, d.center.y}, d.radius});
  for (const msgs::Box& x : o.boxes) map.add(box_obstacle(x));
}

}  // namespace cohort
