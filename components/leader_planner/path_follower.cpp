#include "components/leader_planner/path_follower.h"

namespace cohort {

PathFollower::PathFollower(Builder& b)
    : team_(b.input<msgs::TeamStates>("team", "states of the team's robots")),
      path_(b.input<msgs::Path>("path", "path from this robot's leader_planner", Need::Optional)),
      mode_(b.input<msgs::Mode>("mode", "this robot's mode and leader")),
      cmd_(b.output<msgs::BodyVelocity>("cmd", "body velocity, only while this robot leads a search")),
      memory_(b.state<Memory>("memory", {}, "progress along the path and the last command")) {
  b.doc(
      "Reactive path follower of the searching leader: cruise speed, slows for turns and the path's end, "
      "bounded acceleration; publishes only in Follow mode when leader_id == id.");
  b.rate(50);
  b.feedthrough(true);
  id_ = static_cast<std::int32_t>(b.integer("id").range(1, 1000).doc("this robot's id").required());
  config_.speed = b.real("speed")
                      .unit("m/s")
                      .range(0.01, 5.0)
                      .doc("cruise speed (paper: 1 in simulation, 0.5 real)")
                      .def(1.0);
  config_.accel =
      b.real("accel").unit("m/s^2").range(0.01, 20.0).doc("largest change of the velocity vector").def(1.0);
  config_.brake = b.real("brake")
                      .unit("m/s^2")
                      .range(0.01, 20.0)
                      .doc(
                          "largest change of the velocity vector while faster than the speed profile allows "
                          "(the robot's braking: the NMPFC's a_max)")
                      .def(2.0);
  config_.lateral_accel =
      b.real("lateral_accel").unit("m/s^2").range(0.01, 20.0).doc("centripetal limit in corners").def(0.8);
  config_.min_corner_speed =
      b.real("min_corner_speed").unit("m/s").range(0.0, 5.0).doc("floor of the corner speed").def(0.1);
  config_.lookahead =
      b.real("lookahead").unit("m").range(0.01, 10.0).doc("carrot distance along the path").def(0.5);
  config_.goal_tolerance =
      b.real("goal_tolerance").unit("m").range(0.001, 5.0).doc("stop this close to the path's end").def(0.05);
  config_.turn_rate = b.real("turn_rate").unit("rad/s").range(0.0, 50.0).doc("largest yaw rate").def(3.0);
  config_.turn_accel =
      b.real("turn_accel").unit("rad/s^2").range(0.01, 500.0).doc("largest yaw acceleration").def(8.0);
  config_.heading_gain =
      b.real("heading_gain").unit("1/s").range(0.0, 100.0).doc("yaw rate per heading error").def(3.0);
  if (config_.min_corner_speed > config_.speed) b.problem("min_corner_speed", "must not exceed `speed`");
}

void PathFollower::step(Context& ctx) const {
  Memory& mem = ctx.state(memory_);
  const msgs::Mode* mode = ctx.get(mode_);
  const bool leading = mode && mode->formation == msgs::FormationMode::Follow && mode->leader_id == id_;
  const msgs::TeamStates* team = ctx.get(team_);
  const msgs::RobotState* me = team ? team->find(id_) : nullptr;
  if (!leading || !me) {
    if (leading) ctx.warn("path_follower: own state missing from team");
    mem.tracker.active = false;
    mem.inactive_at = ctx.time();
    return;
  }

  planner::Polyline path;
  std::uint32_t revision = 0;
  const msgs::Path* p = ctx.get(path_);
  if (p && p->robot_id == id_ && p->stamp > mem.inactive_at) {
    revision = p->revision;
    for (const auto& q : p->points) path.push_back({q.x, q.y});
  } else if (p && p->robot_id != id_) {
    ctx.warn("path_follower: path is for another robot, ignored");
  }

  planner::TrackerRobot robot;
  robot.position = {me->pose.x, me->pose.y};
  robot.theta = me->pose.theta;
  robot.velocity = {me->velocity.vx, me->velocity.vy};
  robot.w = me->velocity.w;
  const planner::TrackerCommand c = planner::track(mem.tracker, config_, path, revision, robot, ctx.period());

  msgs::BodyVelocity& cmd = ctx.write(cmd_);
  cmd.id = id_;
  cmd.v = c.v;
  cmd.vn = c.vn;
  cmd.w = c.w;
}

}  // namespace cohort
