#include "components/leader_planner/walls_param.h"

namespace cohort {

std::vector<planner::BoxObstacle> walls_param(Builder& b) {
  const std::vector<double> walls =
      b.reals("walls", std::vector<double>{}, "m", -1e3, 1e3,
              "walls around the field to keep off: [x_min, y_min, x_max, y_max]; [] = none");
  if (walls.empty()) return {};
  if (walls.size() != 4 || !(walls[0] < walls[2]) || !(walls[1] < walls[3])) {
    b.problem("walls",
              "walls must be [] or [x_min, y_min, x_max, y_max] with x_min < x_max and y_min < y_max");
    return {};
  }
  return planner::wall_boxes({{walls[0], walls[1]}, {walls[2], walls[3]}});
}

}  // namespace cohort
