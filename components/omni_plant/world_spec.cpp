#include "components/omni_plant/world_spec.h"

#include <cmath>
#include <set>

namespace cohort::plant {

std::vector<SpecProblem> WorldSpec::problems() const {
  std::vector<SpecProblem> out;
  auto add = [&](const char* p, std::string m) { out.push_back({p, std::move(m)}); };
  if (robots.empty()) add("robots", "the world needs at least one robot");
  std::set<int> ids;
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const auto& r = robots[i];
    if (r.id < 1) add("robots", "row " + std::to_string(i) + ": robot id must be >= 1 (0 is the ball)");
    if (!ids.insert(r.id).second)
      add("robots", "row " + std::to_string(i) + ": robot id " + std::to_string(r.id) + " repeats");
  }
  for (std::size_t i = 0; i < robots.size(); ++i)
    for (std::size_t j = i + 1; j < robots.size(); ++j)
      if (std::hypot(robots[i].x - robots[j].x, robots[i].y - robots[j].y) < 2 * robot_radius)
        add("robots", "robots " + std::to_string(robots[i].id) + " and " + std::to_string(robots[j].id) +
                          " overlap at the start");
  const auto statics = static_shapes();
  for (const auto& r : robots)
    for (std::size_t k = 0; k < statics.size(); ++k)
      if (geom::penetration(statics[k], geom::Shape::disc(r.x, r.y, robot_radius)))
        add("robots", "robot " + std::to_string(r.id) + " starts inside " +
                          (k < discs.size()                  ? "obstacle disc " + std::to_string(k)
                           : k < discs.size() + boxes.size() ? "box " + std::to_string(k - discs.size())
                                                             : std::string("a wall")));
  auto body_ok = [&](int b) { return b == 0 || robot_index(b) >= 0; };
  for (std::size_t i = 0; i < pushes.size(); ++i) {
    if (!body_ok(pushes[i].body))
      add("pushes", "row " + std::to_string(i) + ": no body " + std::to_string(pushes[i].body));
    if (pushes[i].t_end < pushes[i].t_start)
      add("pushes", "row " + std::to_string(i) + ": ends before it starts");
  }
  for (std::size_t i = 0; i < teleports.size(); ++i)
    if (!body_ok(teleports[i].body))
      add("teleports", "row " + std::to_string(i) + ": no body " + std::to_string(teleports[i].body));
  if (ball_friction_period <= 0) add("ball_friction_period", "must be > 0");
  if (substep <= 0) add("substep", "must be > 0");
  return out;
}

int WorldSpec::robot_index(int id) const {
  for (std::size_t i = 0; i < robots.size(); ++i)
    if (robots[i].id == id) return static_cast<int>(i);
  return -1;
}

double WorldSpec::ball_decay_rate() const {
  return ball_friction >= 1.0 ? 0.0 : -std::log(ball_friction) / ball_friction_period;
}

std::vector<geom::Shape> WorldSpec::static_shapes() const {
  std::vector<geom::Shape> s = discs;
  s.insert(s.end(), boxes.begin(), boxes.end());
  if (walls) {
    const double hl = 0.5 * field_length;
    const double hw = 0.5 * field_width;
    const double t = wall_thickness;
    const double long_side = field_length + 2 * t;
    s.push_back(geom::Shape::box(0, hw + 0.5 * t, long_side, t, 0));     // north
    s.push_back(geom::Shape::box(0, -hw - 0.5 * t, long_side, t, 0));    // south
    s.push_back(geom::Shape::box(hl + 0.5 * t, 0, t, field_width, 0));   // east
    s.push_back(geom::Shape::box(-hl - 0.5 * t, 0, t, field_width, 0));  // west
  }
  return s;
}

}  // namespace cohort::plant
