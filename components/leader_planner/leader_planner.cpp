#include "components/leader_planner/leader_planner.h"

#include <algorithm>
#include <cmath>

#include "components/leader_planner/world_inputs.h"

namespace cohort {

namespace {
// The search patterns the planner knows (search_pattern.h).
enum class SearchPattern { Lawnmower };
}  // namespace

LeaderPlanner::LeaderPlanner(Builder& b)
    : team_(b.input<msgs::TeamStates>("team", "states of the team's robots")),
      mode_(b.input<msgs::Mode>("mode", "this robot's mode and leader")),
      obstacles_(b.input<msgs::Obstacles>("obstacles", "disc obstacles to plan around", Need::Optional)),
      boxes_in_(b.input<msgs::Boxes>("boxes", "box obstacles to plan around", Need::Optional)),
      area_in_(
          b.input<msgs::SearchArea>("area", "replaces the `area` parameter while running", Need::Optional)),
      path_(b.output<msgs::Path>("path", "collision-free path through the next search points, on change")),
      waypoint_(b.output<msgs::Waypoint>("waypoint", "search point headed for, every step while leading")),
      memory_(b.state<Memory>("memory", {}, "search pattern, progress and current path")) {
  b.doc(
      "Search planner of the leader in target absence: lawnmower over a preset area, OMPL RRT-Connect "
      "paths around disc and box obstacles (libccd), replanning when blocked or the area changes.");
  b.rate(20);
  b.feedthrough(true);
  id_ = static_cast<std::int32_t>(b.integer("id").range(1, 1000).doc("this robot's id").required());
  const std::vector<double> area = b.reals("area")
                                       .unit("m")
                                       .range(-1e3, 1e3)
                                       .doc("area to search: [x_min, y_min, x_max, y_max]")
                                       .def(std::vector<double>{-6.0, -4.0, 6.0, 4.0});
  if (area.size() != 4 || !(area[0] < area[2]) || !(area[1] < area[3]))
    b.problem("area", "expected [x_min, y_min, x_max, y_max] with x_min < x_max and y_min < y_max");
  else
    area_ = {{area[0], area[1]}, {area[2], area[3]}};
  b.choice<SearchPattern>("pattern")
      .option("lawnmower", SearchPattern::Lawnmower)
      .doc("search pattern (lawnmower: lanes along the longer side, see search_pattern.h)")
      .def(SearchPattern::Lawnmower);
  config_.spacing =
      b.real("spacing").unit("m").range(0.1, 100.0).doc("largest distance between lawnmower lanes").def(3.0);
  // The default inset keeps followers beside or ahead of the leader inside the area: D_val
  // (1.2 m) plus a robot's radius and some room (the NMPFC keeps off walls, but a follower
  // pressed against one leaves its place: components/nmpfc/README.md, decision 10).
  const std::vector<double> margin = b.reals("margin")
                                         .unit("m")
                                         .range(0.0, 100.0)
                                         .doc("inset of the lanes from the area's edges: [x, y]")
                                         .def(std::vector<double>{1.8, 1.8});
  if (margin.size() != 2)
    b.problem("margin", "expected [x, y]");
  else
    config_.margin = {margin[0], margin[1]};
  const double radius =
      b.real("footprint").unit("m").range(0.0, 5.0).doc("radius of the robot's disc footprint").def(0.25);
  const double clearance =
      b.real("clearance").unit("m").range(0.0, 5.0).doc("extra distance kept from obstacles").def(0.15);
  footprint_ = radius + clearance;
  robot_radius_ = radius;
  silent_after_ = b.real("silent_after")
                      .unit("s")
                      .range(0.0, 60.0)
                      .doc("a mate whose state is silent this long is an obstacle where it may have stopped")
                      .def(0.5);
  silent_coast_ =
      b.real("silent_coast")
          .unit("s")
          .range(0.0, 60.0)
          .doc("how long a silent mate may keep moving at its last velocity (watchdog and braking)")
          .def(1.0);
  const Table boxes = b.table("static_boxes")
                          .columns(5)
                          .unit("m, m, m, m, rad")
                          .range(-1e3, 1e3)
                          .doc("boxes known beforehand, as the plant's: [cx, cy, size_x, size_y, theta]")
                          .def(Table{});
  for (const msgs::Box& x : msgs::box_rows(b, "static_boxes", boxes)) boxes_.push_back(box_obstacle(x));
  // The field's walls (the nmpfc's `walls`): every path, lawnmower point and detour keeps the
  // footprint (radius plus clearance) off them, as off any box.
  for (const auto& w : walls_param(b)) boxes_.push_back(w);
  config_.brake_accel = b.real("brake_accel")
                            .unit("m/s^2")
                            .range(0.0, 20.0)
                            .doc(
                                "the path follower's braking (its `brake`): a new search first runs on "
                                "straight to where the robot stops (0: from the robot)")
                            .def(2.0);
  config_.reach_tolerance =
      b.real("reach_tolerance").unit("m").range(0.01, 10.0).doc("a search point is reached within").def(0.4);
  config_.horizon =
      static_cast<int>(b.integer("horizon").range(1, 16).doc("search-pattern legs each path covers").def(2));
  config_.deviation = b.real("deviation")
                          .unit("m")
                          .range(0.05, 100.0)
                          .doc("distance from the path that forces a replan")
                          .def(1.0);
  config_.bounds_margin =
      b.real("bounds_margin")
          .unit("m")
          .range(0.0, 100.0)
          .doc("how far beyond the area the footprint may go around obstacles (0: the area edge is a wall)")
          .def(0.0);
  config_.max_iterations = static_cast<int>(b.integer("max_iterations")
                                                .range(10, 1000000)
                                                .doc("RRT-Connect iterations per leg before giving up")
                                                .def(5000));
  config_.range =
      b.real("range").unit("m").range(0.0, 100.0).doc("RRT-Connect edge length (0: OMPL's default)").def(0.0);
  config_.retry_after =
      b.real("retry_after").unit("s").range(0.0, 60.0).doc("wait after a failed replan").def(0.5);
}

void LeaderPlanner::step(Context& ctx) const {
  Memory& mem = ctx.state(memory_);
  const msgs::TeamStates* team = ctx.get(team_);
  if (team)
    for (const auto& r : team->robots)
      planner::hear(mem.heard, r.id, r.stamp, {r.pose.x, r.pose.y}, {r.velocity.vx, r.velocity.vy},
                    ctx.time());
  const msgs::Mode* mode = ctx.get(mode_);
  const bool leading = mode && mode->formation == msgs::FormationMode::Follow && mode->leader_id == id_;
  if (!leading) {
    if (mem.active) planner::reset_search(mem.search);
    mem.active = false;
    return;
  }
  const msgs::RobotState* me = team ? team->find(id_) : nullptr;
  if (!me) {
    ctx.warn("leader_planner: own state missing from team");
    return;
  }
  mem.active = true;

  planner::ObstacleMap map(footprint_);
  for (const auto& box : boxes_) map.add(box);
  add_obstacles(map, ctx.get(obstacles_), ctx.get(boxes_in_), ctx,
                "leader_planner: an obstacle with a non-finite value or a negative size was ignored");
  for (const auto& s : planner::silent_reaches(mem.heard, id_, ctx.time(), silent_after_, silent_coast_))
    map.add(planner::DiscObstacle{s.center, robot_radius_ + s.reach});

  planner::Rect area = area_;
  if (const msgs::SearchArea* a = ctx.get(area_in_)) {
    if (a->min.x < a->max.x && a->min.y < a->max.y)
      area = {{a->min.x, a->min.y}, {a->max.x, a->max.y}};
    else
      ctx.warn("leader_planner: empty search area on input ignored");
  }

  const planner::P2 robot{me->pose.x, me->pose.y};
  const planner::SearchStep r = planner::search_step(mem.search, config_, map, area, robot, ctx.time(),
                                                     ctx.seed(), {me->velocity.vx, me->velocity.vy});
  if (r.skipped) ctx.warn("leader_planner: search point unreachable, skipped");
  if (r.failed) ctx.warn("leader_planner: no collision-free path to the next search point");

  const planner::SearchState& s = mem.search;
  if (r.replanned) {
    msgs::Path& p = ctx.write(path_);
    p.robot_id = id_;
    p.revision = s.revision;
    p.stamp = ctx.time();
    p.points.clear();
    for (const auto& q : s.path) p.points.push_back({q.x, q.y});
  }
  if (!s.pattern.empty()) {
    msgs::Waypoint& w = ctx.write(waypoint_);
    const planner::P2 q = s.pattern[std::min(s.next, s.pattern.size() - 1)];
    w.robot_id = id_;
    w.position = {q.x, q.y};
    w.index = static_cast<std::int32_t>(s.next);
    w.count = static_cast<std::int32_t>(s.pattern.size());
    w.sweep = s.sweep;
    w.stamp = ctx.time();
  }
}

}  // namespace cohort
