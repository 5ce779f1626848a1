#include "components/leader_planner/approach.h"

#include <cmath>

#include "components/leader_planner/world_inputs.h"

namespace cohort {

Approach::Approach(Builder& b)
    : team_(b.input<msgs::TeamStates>("team", "states of the team's robots; own state found by `id`")),
      target_(b.input<msgs::TargetEstimate>("target", "this robot's target estimate", Need::Optional)),
      mode_(b.input<msgs::Mode>("mode", "this robot's mode: plans only in Track (absent = Track)",
                                Need::Optional)),
      obstacles_(b.input<msgs::Obstacles>("obstacles", "disc obstacles", Need::Optional)),
      boxes_in_(b.input<msgs::Boxes>("boxes", "box obstacles", Need::Optional)),
      detour_(b.output<msgs::Detour>("detour",
                                     "next waypoint round what blocks the line to the target, or inactive")),
      memory_(b.state<Memory>("memory", {}, "the current detour path")) {
  b.doc(
      "Track-mode detour of one robot: when the straight line to the target is blocked (swept footprint "
      "against discs, boxes and walls), the next waypoint of an OMPL RRT-Connect path round, else none.");
  b.rate(10);  // the NMPFC's rate
  b.feedthrough(true);
  id_ = static_cast<std::int32_t>(b.integer("id").range(1, 1000).doc("this robot's id").required());
  const double radius =
      b.real("footprint").unit("m").range(0.0, 5.0).doc("radius of the robot's disc footprint").def(0.25);
  const double clearance =
      b.real("clearance").unit("m").range(0.0, 5.0).doc("extra distance kept from obstacles").def(0.15);
  footprint_ = radius + clearance;
  config_.d_val = b.real("d_val")
                      .unit("m")
                      .range(0.0, 100.0)
                      .doc("D_val: the line is judged up to this distance short of the target")
                      .def(1.2);
  config_.lookahead =
      b.real("lookahead").unit("m").range(0.05, 10.0).doc("waypoint distance ahead along the path").def(1.0);
  config_.replan_shift = b.real("replan_shift")
                             .unit("m")
                             .range(0.01, 100.0)
                             .doc("the target moved this far from the planned one: replan")
                             .def(0.5);
  config_.deviation = b.real("deviation")
                          .unit("m")
                          .range(0.05, 100.0)
                          .doc("distance from the path that forces a replan")
                          .def(2.0);
  config_.max_iterations = static_cast<int>(
      b.integer("max_iterations").range(10, 1000000).doc("RRT-Connect iterations per plan").def(5000));
  config_.retry_after =
      b.real("retry_after").unit("s").range(0.0, 60.0).doc("wait after a failed plan").def(0.5);
  const std::vector<double> area =
      b.reals("area")
          .unit("m")
          .range(-1e3, 1e3)
          .doc("region the planner samples when there are no walls: [x_min, y_min, x_max, y_max]")
          .def(std::vector<double>{-6.0, -4.0, 6.0, 4.0});
  if (area.size() != 4 || !(area[0] < area[2]) || !(area[1] < area[3]))
    b.problem("area", "expected [x_min, y_min, x_max, y_max] with x_min < x_max and y_min < y_max");
  else
    bounds_ = {{area[0], area[1]}, {area[2], area[3]}};
  boxes_ = walls_param(b, &field_);
}

planner::Rect Approach::sampling_bounds(double x, double y, const msgs::TargetEstimate& target) const {
  // The field inside its walls when they are known (a detour may leave the searched area), else
  // the area; grown to hold the robot and the target when they are outside it (a ball thrown out
  // of the area), so the planner can reach them.
  constexpr double kMargin = 1.0;  // [m] room round a point outside the region
  planner::Rect r = field_ ? *field_ : bounds_;
  for (const planner::P2 p : {planner::P2{x, y}, planner::P2{target.position.x, target.position.y}}) {
    if (p.x < r.min.x) r.min.x = p.x - kMargin;
    if (p.x > r.max.x) r.max.x = p.x + kMargin;
    if (p.y < r.min.y) r.min.y = p.y - kMargin;
    if (p.y > r.max.y) r.max.y = p.y + kMargin;
  }
  return r;
}

void Approach::step(Context& ctx) const {
  Memory& mem = ctx.state(memory_);
  msgs::Detour& out = ctx.write(detour_);
  out = msgs::Detour{};
  out.robot_id = id_;
  out.stamp = ctx.time();
  const msgs::Mode* mode = ctx.get(mode_);
  const msgs::TeamStates* team = ctx.get(team_);
  const msgs::RobotState* me = team ? team->find(id_) : nullptr;
  const msgs::TargetEstimate* target = ctx.get(target_);
  const bool track = !mode || mode->formation == msgs::FormationMode::Track;
  const bool finite_target = target && std::isfinite(target->position.x) && std::isfinite(target->position.y);
  if (!track || !me || !finite_target || !std::isfinite(me->pose.x) || !std::isfinite(me->pose.y)) {
    if (track && !me) ctx.warn("approach: own state missing from team");
    mem.approach.path.clear();
    out.revision = mem.approach.revision;
    return;
  }

  planner::ObstacleMap map(footprint_);
  for (const auto& w : boxes_) map.add(w);
  add_obstacles(map, ctx.get(obstacles_), ctx.get(boxes_in_), ctx,
                "approach: an obstacle with a non-finite value or a negative size was ignored");

  const planner::ApproachStep r = planner::approach_step(
      mem.approach, config_, map, sampling_bounds(me->pose.x, me->pose.y, *target), {me->pose.x, me->pose.y},
      {target->position.x, target->position.y}, ctx.time(), ctx.seed());
  if (r.failed) ctx.warn("approach: line to the target blocked and no path round found");
  out.active = r.detour;
  out.waypoint = {r.waypoint.x, r.waypoint.y};
  out.goal = {mem.approach.goal.x, mem.approach.goal.y};
  out.revision = mem.approach.revision;
}

}  // namespace cohort
