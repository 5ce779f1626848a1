#include "components/msgs/world_reading.h"

#include <cmath>
#include <initializer_list>

namespace cohort::msgs {
namespace {

bool finite(std::initializer_list<double> v) {
  for (double x : v)
    if (!std::isfinite(x)) return false;
  return true;
}

bool usable(const Disc& d) {
  return finite({d.center.x, d.center.y, d.radius}) && d.radius >= 0;
}

bool usable(const Box& b) {
  return finite({b.center.x, b.center.y, b.size_x, b.size_y, b.theta}) && b.size_x >= 0 && b.size_y >= 0;
}

// Appends the usable entries of `in` to `out`; returns whether one was left out.
template <class T, std::size_t N>
bool append_usable(const Bounded<T, N>& in, Bounded<T, N>& out) {
  bool left_out = false;
  for (const T& x : in) {
    if (usable(x))
      out.push_back(x);
    else
      left_out = true;
  }
  return left_out;
}

}  // namespace

std::optional<Field> walls_param(Builder& b) {
  const std::vector<double> walls =
      b.reals("walls")
          .unit("m")
          .range(-1e3, 1e3)
          .doc("walls around the field to keep off: [x_min, y_min, x_max, y_max]; [] = none")
          .def(std::vector<double>{});
  if (walls.empty()) return std::nullopt;
  if (walls.size() != 4 || !(walls[0] < walls[2]) || !(walls[1] < walls[3])) {
    b.problem("walls",
              "walls must be [] or [x_min, y_min, x_max, y_max] with x_min < x_max and y_min < y_max");
    return std::nullopt;
  }
  return Field{walls[0], walls[1], walls[2], walls[3]};
}

std::vector<Disc> disc_rows(Builder& b, const std::string& param, const Table& rows) {
  std::vector<Disc> out;
  bool bad = false;
  for (const auto& r : rows) {
    if (r.size() < 3) continue;  // the loader checks the row size; never read past a short row
    if (!(r[2] > 0)) {
      bad = true;
      continue;
    }
    out.push_back(Disc{{r[0], r[1]}, r[2]});
  }
  if (bad) b.problem(param, "obstacle radius must be > 0");
  return out;
}

std::vector<Box> box_rows(Builder& b, const std::string& param, const Table& rows) {
  std::vector<Box> out;
  bool bad = false;
  for (const auto& r : rows) {
    if (r.size() < 5) continue;  // the loader checks the row size; never read past a short row
    if (!(r[2] > 0 && r[3] > 0)) {
      bad = true;
      continue;
    }
    out.push_back(Box{{r[0], r[1]}, r[2], r[3], r[4]});
  }
  if (bad) b.problem(param, "box sizes must be > 0");
  return out;
}

UsableObstacles usable_obstacles(const Obstacles* discs, const Boxes* boxes, Context& ctx,
                                 const char* warning) {
  UsableObstacles out;
  if (discs && append_usable(discs->discs, out.discs)) out.left_out = true;
  if (boxes && append_usable(boxes->items, out.boxes)) out.left_out = true;
  if (out.left_out) ctx.warn(warning);
  return out;
}

}  // namespace cohort::msgs
