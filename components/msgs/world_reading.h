// The one reading of the static world for every family: the field's walls (a parameter), tables
// of discs and boxes (parameters) and the disc and box obstacles of the inputs, each with one rule
// for a bad value.
// In components/msgs, not components/geometry: it reads the framework's parameters and inputs.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "components/msgs/boxes.h"
#include "components/msgs/world.h"
#include "framework/core/component.h"
#include "framework/core/context.h"

namespace cohort::msgs {

/// The field inside its walls [m].
struct Field {
  double x_min = 0;
  double y_min = 0;
  double x_max = 0;
  double y_max = 0;
};

/// Declares the parameter `walls` ([x_min, y_min, x_max, y_max] [m], or [] for none) and returns
/// the field inside them (nothing for []); a malformed value is reported as a problem of `walls`.
std::optional<Field> walls_param(Builder& b);

/// The discs of the table parameter `param`, rows [x, y, radius] [m]. Rows whose radius is not
/// > 0 are left out and reported once as a problem of `param`.
std::vector<Disc> disc_rows(Builder& b, const std::string& param, const Table& rows);

/// The boxes of the table parameter `param`, rows [cx, cy, size_x, size_y, theta] [m, rad]. Rows
/// with a size that is not > 0 are left out and reported once as a problem of `param`.
std::vector<Box> box_rows(Builder& b, const std::string& param, const Table& rows);

/// The obstacles of the inputs that can be used, in input order.
struct UsableObstacles {
  Bounded<Disc, kMaxObstacles> discs;
  Bounded<Box, kMaxObstacles> boxes;
  bool left_out = false;  ///< an entry was bad: left out, and the warning counted
};

/// Reads the disc and box obstacle inputs (either may be null). An entry with a non-finite value
/// or a negative radius (size) is left out and the step counts `warning` once (a string literal,
/// as Context::warn wants): no component stops on a bad obstacle, and no bad value reaches libccd,
/// OMPL or a cost.
UsableObstacles usable_obstacles(const Obstacles* discs, const Boxes* boxes, Context& ctx,
                                 const char* warning);

}  // namespace cohort::msgs
