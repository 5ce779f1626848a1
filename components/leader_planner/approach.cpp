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
  id_ = static_cast<std::int32_t>(b.integer("id", std::nullopt, 1, 1000, "this robot's id"));
  const double radius = b.real("footprint", 0.25, "m", 0.0, 5.0, "radius of the robot's disc footprint");
  const double clearance = b.real("clearance", 0.15, "m", 0.0, 5.0, "extra distance kept from obstacles");
  footprint_ = radius + clearance;
  config_.d_val = b.real("d_val", 1.2, "m", 0.0, 100.0,
                         "D_val: the line is judged up to this distance short of the target");
  config_.lookahead = b.real("lookahead", 1.0, "m", 0.05, 10.0, "waypoint distance ahead along the path");
  config_.replan_shift =
      b.real("replan_shift", 0.5, "m", 0.01, 100.0, "the target moved this far from the planned one: replan");
  config_.deviation =
      b.real("deviation", 2.0, "m", 0.05, 100.0, "distance from the path that forces a replan");
  config_.max_iterations =
      static_cast<int>(b.integer("max_iterations", 5000, 10, 1000000, "RRT-Connect iterations per plan"));
  config_.retry_after = b.real("retry_after", 0.5, "s", 0.0, 60.0, "wait after a failed plan");
  const std::vector<double> area =
      b.reals("area", std::vector<double>{-6.0, -4.0, 6.0, 4.0}, "m", -1e3, 1e3,
              "region the planner samples when there are no walls: [x_min, y_min, x_max, y_max]");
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
  const bool track = !mode || mode->mode == msgs::FormationMode::Track;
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
