#include "components/nmpfc/nmpfc_component.h"

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "components/msgs/world_reading.h"
#include "components/nmpfc/limits.h"
#include "components/nmpfc/side.h"
#include "components/nmpfc/team.h"

namespace cohort::nmpfc {

namespace {

// A target (or leader) nearer than this is "at zero distance": no bearing to face [m].
constexpr double kZeroDistance = 1e-3;

bool finite(const msgs::Pose2& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.theta);
}
bool finite(const msgs::Twist2& v) {
  return std::isfinite(v.vx) && std::isfinite(v.vy) && std::isfinite(v.w);
}
bool finite(const msgs::RobotState& r) {
  return finite(r.pose) && finite(r.velocity);
}
bool finite(const msgs::Vec2& v) {
  return std::isfinite(v.x) && std::isfinite(v.y);
}
bool finite(const BodyCmd& u) {
  return std::isfinite(u.v) && std::isfinite(u.vn) && std::isfinite(u.w);
}

msgs::BodyVelocity to_msg(const BodyCmd& u, std::int32_t id) {
  return msgs::BodyVelocity{id, u.v, u.vn, u.w};
}

}  // namespace

NmpfcComponent::NmpfcComponent(Builder& b)
    : team_(b.input<msgs::TeamStates>("team", "states of the whole team; own state found by `id`")),
      target_(b.input<msgs::TargetEstimate>("target", "the target estimate (Track mode)", Need::Optional)),
      mode_(
          b.input<msgs::Mode>("mode", "track the target or follow a leader; absent = track", Need::Optional)),
      obstacles_(b.input<msgs::Obstacles>("obstacles", "static disc obstacles", Need::Optional)),
      boxes_(b.input<msgs::Boxes>("boxes", "static box obstacles, avoided as the discs are", Need::Optional)),
      detour_(b.input<msgs::Detour>("detour", "Track mode: waypoint round what blocks the line to the target",
                                    Need::Optional)),
      cmd_(b.output<msgs::BodyVelocity>("cmd", "body-frame velocity command U(k), id set")),
      plan_(b.output<msgs::NmpfcPlan>("plan", "predicted trajectory, cost terms, iterations, warnings")),
      memory_(b.state<Memory>("memory", Memory{}, "last solution and last command")) {
  b.doc(
      "Nonlinear model predictive formation controller (paper section 2): cost (18) tracking the "
      "target, cost (19) following a leader, RPROP with an exact gradient");
  b.rate(10);
  b.feedthrough(true);

  id_ = static_cast<std::int32_t>(b.integer("id").range(0, 1000000).doc("own robot id").required());
  p_val_ = b.real("p_val")
               .range(-1, 1)
               .doc("P_val of (18d): -1 behind the moving target, 0 beside, 1 in front")
               .def(0.0);
  p_val_follow_ = b.real("p_val_follow")
                      .range(-1, 1)
                      .doc("P_val of (19c): 1 behind the leader, 0 beside, -1 ahead of it")
                      .def(1.0);
  scale_to_team_ = b.flag("team_scaling")
                       .doc("D_M and the close zone no wider than the team's ring spacing at D_val (README)")
                       .def(true);
  use_detour_ = b.flag("detour")
                    .doc("in Track mode, while the `detour` input is active, head for its waypoint (README)")
                    .def(true);

  CostSettings& c = config_.cost;
  Weights& w = c.w;
  c.d_val =
      b.real("d_val").unit("m").range(0, 100).doc("D_val: distance kept to the target or leader").def(1.2);
  c.d_m = b.real("d_m").unit("m").range(1e-3, 100).doc("D_M: mates closer than this cost (18e)").def(1.5);
  c.d_o = b.real("d_o")
              .unit("m")
              .range(1e-3, 100)
              .doc("D_O: obstacle edges closer than this cost (18f)")
              .def(1.5);
  c.d_close = b.real("d_close")
                  .unit("m")
                  .range(1e-3, 100)
                  .doc("mates' centres closer than this cost lambda_close more")
                  .def(0.8);
  c.d_close_o = b.real("d_close_o")
                    .unit("m")
                    .range(1e-3, 100)
                    .doc("obstacle edges closer than this cost lambda_close more")
                    .def(0.55);
  c.d_close_t = b.real("d_close_t")
                    .unit("m")
                    .range(0, 100)
                    .doc("Track mode: a target closer than this costs lambda_close more (0 = none)")
                    .def(0.6);
  c.d_behind_o = b.real("d_behind_o")
                     .unit("m")
                     .range(0, 100)
                     .doc(
                         "Track mode, still target: discs this far beyond the robot from the target cost "
                         "nothing in (18f) (README; 0 = never)")
                     .def(0.4);
  c.d_wall = b.real("d_wall")
                 .unit("m")
                 .range(1e-3, 100)
                 .doc("walls closer than this cost (18f)/(19e) (README)")
                 .def(0.7);
  w.a = b.real("lambda_a")
            .range(0, 1e12)
            .doc("(18a) weight, per determinant of the ideal formation (README)")
            .def(300);
  w.l0 = b.real("lambda_0").unit("1/m").range(0, 1e12).doc("(18b)/(19a) distance, Table 1").def(505);
  w.l1 = b.real("lambda_1").unit("1/rad").range(0, 1e12).doc("(18c)/(19b) facing, Table 1").def(918);
  w.l2 = b.real("lambda_2")
             .range(0, 1e12)
             .doc("(18d)/(19c) position relative to the velocity, Table 1")
             .def(297);
  w.l3 = b.real("lambda_3").range(0, 1e12).doc("(18e)/(19d) mates, Table 1").def(510);
  w.l4 = b.real("lambda_4").range(0, 1e12).doc("(18f)/(19e) obstacles, Table 1").def(500);
  w.l5 = b.real("lambda_5").unit("s/m").range(0, 1e12).doc("(18g)/(19f) change of control, Table 1").def(5.0);
  w.rest = b.real("lambda_rest")
               .unit("s/m")
               .range(0, 1e12)
               .doc("rest term: velocity relative to the target (README)")
               .def(20);
  w.close =
      b.real("lambda_close").range(0, 1e12).doc("close zone inside d_close / d_close_o (README)").def(2000);
  w.spread = b.real("lambda_spread")
                 .range(0, 1e12)
                 .doc("spread term: the team's mean unit bearing (README)")
                 .def(300);
  w.side = b.real("lambda_side")
               .range(0, 1e12)
               .doc("Follow mode: push round the committed way to a place far round a moving leader (README)")
               .def(250);
  c.n1 = static_cast<int>(
      b.integer("n1").range(1, kMaxHorizon).doc("N1: first predicted step that costs").def(1));
  c.np = static_cast<int>(b.integer("np").range(1, kMaxHorizon).doc("Np: prediction horizon [steps]").def(7));
  c.nc = static_cast<int>(b.integer("nc").range(1, kMaxControls).doc("Nc: control horizon [moves]").def(2));
  c.T = b.real("T").unit("s").range(1e-3, 10).doc("prediction step").def(0.1);
  c.k1 = b.real("k1").range(1e-12, 1e6).doc("K1 of eq. 17 (= Ka)").def(0.01);
  c.k2 = b.real("k2").unit("m").range(1e-12, 1e6).doc("K2 of eq. 17 (= Kb + Ka Kb)").def(0.0012);
  c.b_fc = b.real("b_fc")
               .range(0, 1)
               .doc("ball friction per prediction step, eq. 7 (1 = constant velocity)")
               .def(1.0);
  c.still_speed =
      b.real("still_speed")
          .unit("m/s")
          .range(0, 100)
          .doc("target (leader) speed below which it counts as still in (18d)/(19c) and the rest term")
          .def(0.1);
  c.moving_speed = b.real("moving_speed")
                       .unit("m/s")
                       .range(0, 100)
                       .doc("target (leader) speed from which (18d)/(19c) and the rest term count it fully")
                       .def(0.3);
  if (c.moving_speed < c.still_speed) b.problem("moving_speed", "moving_speed must be >= still_speed");
  still_.moving_speed = c.moving_speed;
  still_.release = b.real("still_release")
                       .unit("m")
                       .range(0, 100)
                       .doc(
                           "a target at rest is held at the mean of its estimates until one is this far off "
                           "(0 = off; README)")
                       .def(0.15);
  still_.window = static_cast<int>(
      b.integer("still_window").range(1, 100000).doc("estimates in that mean, at most [steps]").def(10));
  c.smoothing = b.real("smoothing").range(0, 1).doc("epsilon smoothing every 1-norm (0 = exact)").def(0);
  c.facing = b.choice<Facing>("facing")
                 .option("predicted", Facing::Predicted)
                 .option("current", Facing::Current)
                 .doc("heading in (18c)/(19b): predicted theta(k+i) or the printed theta(k)")
                 .def(Facing::Predicted);
  c.proximity = b.choice<Proximity>("proximity")
                    .option("one_sided", Proximity::OneSided)
                    .option("literal", Proximity::Literal)
                    .doc("(18e-f): max(1 - d/D, 0) or the printed max(|1 - d/D|, 0)")
                    .def(Proximity::OneSided);
  c.merge = b.choice<Merge>("merge")
                .option("information", Merge::Information)
                .option("intersection", Merge::Intersection)
                .doc("(18a) merge: information sum (paper) or covariance intersection")
                .def(Merge::Information);
  c.uncertainty = b.choice<Uncertainty>("uncertainty")
                      .option("outside", Uncertainty::Outside)
                      .option("ranges", Uncertainty::Ranges)
                      .option("bearings", Uncertainty::Bearings)
                      .doc(
                          "(18a): eq. 17 at the distance but not inside D_val, at the distance (printed), or "
                          "at D_val on each line of sight")
                      .def(Uncertainty::Outside);
  Limits& l = config_.limits;
  l.v_max = b.real("v_max")
                .unit("m/s")
                .range(1e-3, 100)
                .doc("speed limit |(v, vn)| (paper: 1.5 simulation, 0.7 real)")
                .def(1.5);
  l.w_max = b.real("w_max").unit("rad/s").range(1e-3, 100).doc("turn-rate limit").def(3.0);
  l.a_max = b.real("a_max").unit("m/s^2").range(1e-3, 1000).doc("translational acceleration limit").def(2.0);
  l.alpha_max =
      b.real("alpha_max").unit("rad/s^2").range(1e-3, 1000).doc("angular acceleration limit").def(12.0);
  RpropParams& r = config_.rprop;
  r.iterations = static_cast<int>(
      b.integer("iterations").range(0, 100000).doc("most RPROP iterations (paper: 20)").def(100));
  r.eta_plus = b.real("rprop_eta_plus").range(1.0001, 10).doc("RPROP step growth").def(1.2);
  r.eta_minus = b.real("rprop_eta_minus").range(1e-3, 0.9999).doc("RPROP step shrink").def(0.5);
  r.step0_v = b.real("rprop_step0_v")
                  .unit("m/s")
                  .range(1e-9, 100)
                  .doc("first step of the speed coordinates")
                  .def(0.1);
  r.step0_w = b.real("rprop_step0_w")
                  .unit("rad/s")
                  .range(1e-9, 100)
                  .doc("first step of the turn-rate coordinate")
                  .def(0.2);
  r.tol = b.real("rprop_tol").range(0, 1).doc("stop when every step is below this").def(1e-5);
  config_.coordinates =
      b.choice<Coordinates>("coordinates")
          .option("target", Coordinates::Target)
          .option("body", Coordinates::Body)
          .doc("RPROP coordinates: target-centred (radial, tangential, relative turn) or body")
          .def(Coordinates::Target);
  config_.gradient = b.choice<Gradient>("gradient")
                         .option("exact", Gradient::Exact)
                         .option("central", Gradient::CentralDifference)
                         .doc("exact (reverse-mode) gradient or central differences")
                         .def(Gradient::Exact);
  config_.symmetry_break =
      b.flag("symmetry_break")
          .doc("a robot blocked by a nearer mate passes it on the left when exactly symmetric")
          .def(true);
  if (const std::optional<msgs::Field> f = msgs::walls_param(b))
    walls_ = field_walls(f->x_min, f->y_min, f->x_max, f->y_max), n_walls_ = 4;
  if (c.n1 > c.np) b.problem("n1", "n1 must not exceed np");
  if (c.nc > c.np) b.problem("nc", "nc must not exceed np");
  const std::string err = validate(config_);
  if (err.empty()) return;
  b.problem("np", err);
}

void NmpfcComponent::step(Context& ctx) const {
  Memory& mem = ctx.state(memory_);
  const bool sent_before = mem.sent_last;
  mem.sent_last = false;
  // The leader in Follow mode is driven by its path follower: publish no cmd at all.
  const msgs::Mode* mode = ctx.get(mode_);
  if (mode && mode->formation == msgs::FormationMode::Follow && mode->leader_id == id_) return lead(ctx, mem);

  StepInput in;
  // Until we know better, braking starts from the last command we sent (or rest).
  in.previous = sent_before ? mem.last : BodyCmd{};
  if (const std::optional<StopReason> why = read(ctx, mode, sent_before, in))
    return stop(ctx, mem, in.previous, *why);
  hold_target(mem, in);
  const Config c = config_for(in);
  mem.side = follow_side(c.cost, in.problem, mem.side);
  in.problem.side = mem.side;
  const Controls start = mem.has_solution ? shift(mem.u, c.cost.nc) : hold(in.previous, c.cost.nc);
  const Solution sol = solve(c, in.problem, start);
  if (!finite(sol.command))
    return stop(ctx, mem, in.previous, {msgs::kNmpfcSolutionNotFinite, "nmpfc: solution not finite"});
  publish(ctx, mem, in, c, sol);
}

std::optional<StopReason> NmpfcComponent::read(Context& ctx, const msgs::Mode* mode, bool sent_before,
                                               StepInput& in) const {
  const msgs::TeamStates* team = ctx.get(team_);
  if (!team) return StopReason{msgs::kNmpfcNoTeam, "nmpfc: no team states"};
  const msgs::RobotState* own = team->find(id_);
  if (!own) return StopReason{msgs::kNmpfcOwnMissing, "nmpfc: own id missing from the team"};
  if (!finite(*own)) return StopReason{msgs::kNmpfcOwnNotFinite, "nmpfc: own state not finite"};

  // U(k-1): what we sent last step, or else what the robot does (another driver, or a start).
  if (!sent_before) {
    in.previous =
        clamp_speed(body_command(Vec2(own->velocity.vx, own->velocity.vy), own->velocity.w, own->pose.theta),
                    config_.limits);
  }
  Problem& p = in.problem;
  in.follow = mode && mode->formation == msgs::FormationMode::Follow;
  in.leader_id = in.follow ? mode->leader_id : 0;
  p.mode = in.follow ? CostMode::Follow : CostMode::Track;
  p.pose = Pose{own->pose.x, own->pose.y, own->pose.theta};
  p.previous = in.previous;
  p.dt = ctx.period();
  if (const std::optional<StopReason> why = read_center(ctx, *team, in)) return why;
  if ((p.center.position - p.pose.position()).norm() < kZeroDistance)
    return StopReason{msgs::kNmpfcTargetAtRobot, "nmpfc: target at zero distance"};
  if (const std::optional<StopReason> why = read_mates(*team, p)) return why;
  read_obstacles(ctx, in);
  return std::nullopt;
}

std::optional<StopReason> NmpfcComponent::read_center(Context& ctx, const msgs::TeamStates& team,
                                                      StepInput& in) const {
  Problem& p = in.problem;
  if (in.follow) {
    const msgs::RobotState* leader = team.find(in.leader_id);
    if (!leader) return StopReason{msgs::kNmpfcLeaderMissing, "nmpfc: leader missing from the team"};
    if (!finite(*leader)) return StopReason{msgs::kNmpfcLeaderNotFinite, "nmpfc: leader state not finite"};
    p.center.position = Vec2(leader->pose.x, leader->pose.y);
    p.center.velocity = Vec2(leader->velocity.vx, leader->velocity.vy);
    return std::nullopt;
  }
  const msgs::TargetEstimate* target = ctx.get(target_);
  if (!target) return StopReason{msgs::kNmpfcNoTarget, "nmpfc: no target estimate"};
  if (!finite(target->position) || !finite(target->velocity))
    return StopReason{msgs::kNmpfcTargetNotFinite, "nmpfc: target estimate not finite"};
  p.center.position = Vec2(target->position.x, target->position.y);
  p.center.velocity = Vec2(target->velocity.x, target->velocity.y);
  // A detour (decision 12): the straight line to the target is blocked, and the paper's cost
  // would hold the robot in front of the obstacle. Head for the waypoint instead: (19a) with
  // D = 0 toward a still point, facing it, mates and obstacles as always; no (18a), spread or
  // rest term (there is no formation to form round a waypoint, and the rest term would brake).
  const msgs::Detour* d = use_detour_ ? ctx.get(detour_) : nullptr;
  if (d && d->active && d->robot_id == id_ && finite(d->waypoint) &&
      (Vec2(d->waypoint.x, d->waypoint.y) - p.pose.position()).norm() >= kZeroDistance) {
    in.detouring = true;
    p.mode = CostMode::Follow;
    p.center.position = Vec2(d->waypoint.x, d->waypoint.y);
    p.center.velocity = Vec2::Zero();
  }
  return std::nullopt;
}

std::optional<StopReason> NmpfcComponent::read_mates(const msgs::TeamStates& team, Problem& p) const {
  // A mate we cannot place is one we might hit: stop, as for any bad input.
  for (const msgs::RobotState& r : team.robots) {
    if (r.id == id_) continue;
    if (!finite(r)) return StopReason{msgs::kNmpfcMateNotFinite, "nmpfc: mate state not finite"};
    if (p.n_mates < kMaxMates)
      p.mates[p.n_mates++] = Mate{Vec2(r.pose.x, r.pose.y), Vec2(r.velocity.vx, r.velocity.vy)};
  }
  return std::nullopt;
}

void NmpfcComponent::read_obstacles(Context& ctx, StepInput& in) const {
  // An obstacle we cannot place is left out with a warning, as by every family (world_reading.h).
  const msgs::UsableObstacles world =
      msgs::usable_obstacles(ctx.get(obstacles_), ctx.get(boxes_), ctx,
                             "nmpfc: an obstacle with a non-finite value or a negative size was ignored");
  if (world.left_out) in.warnings |= msgs::kNmpfcObstacleNotFinite;
  Problem& p = in.problem;
  for (const msgs::Disc& d : world.discs)
    if (p.n_obstacles < kMaxObstacles)
      p.obstacles[p.n_obstacles++] = DiscObstacle{{d.center.x, d.center.y}, d.radius};
  for (const msgs::Box& bx : world.boxes)
    if (p.n_boxes < kMaxObstacles)
      p.boxes[p.n_boxes++] = make_box(Vec2(bx.center.x, bx.center.y), bx.size_x, bx.size_y, bx.theta);
  p.n_walls = n_walls_;
  p.walls = walls_;
}

void NmpfcComponent::hold_target(Memory& mem, StepInput& in) const {
  if (in.follow || in.detouring || still_.release <= 0) {
    mem.still.holding = false;
    return;
  }
  in.problem.center = hold_still(mem.still, in.problem.center, still_);
}

Config NmpfcComponent::config_for(const StepInput& in) const {
  Config c = config_;
  if (scale_to_team_) c.cost = for_team(c.cost, 1 + in.problem.n_mates);
  c.cost.p_val = in.follow ? p_val_follow_ : p_val_;
  if (in.detouring) {
    c.cost.d_val = 0;
    c.cost.w.rest = 0;
  }
  return c;
}

void NmpfcComponent::publish(Context& ctx, Memory& mem, const StepInput& in, const Config& c,
                             const Solution& sol) const {
  const BodyCmd u = sol.command;
  ctx.publish(cmd_, to_msg(u, id_));
  mem.sent_last = true;
  mem.last = u;
  mem.u = sol.u;
  mem.has_solution = true;

  msgs::NmpfcPlan& plan = ctx.write(plan_);
  plan = msgs::NmpfcPlan{};
  plan.robot_id = id_;
  plan.mode = in.follow ? msgs::FormationMode::Follow : msgs::FormationMode::Track;
  plan.leader_id = in.leader_id;
  plan.stamp = ctx.time();
  plan.status = msgs::NmpfcStatus::Solved;
  plan.command = to_msg(u, id_);
  for (int i = 0; i <= c.cost.np; ++i) {
    const Pose& q = sol.trajectory[i];
    plan.trajectory.push_back(msgs::Pose2{q.x, q.y, q.theta});
  }
  for (int m = 0; m < c.cost.nc; ++m) plan.controls.push_back(to_msg(move(sol.u, m), id_));
  const Terms& t = sol.terms;
  // The spread term is reported with (18a): both judge the arrangement of the team's bearings.
  const double covariance = t.covariance + t.spread;
  plan.terms = msgs::NmpfcTerms{covariance,  t.distance, t.facing, t.position, t.mates,
                                t.obstacles, t.effort,   t.rest,   t.total};
  plan.cost_start = sol.stats.start;
  plan.iterations = sol.stats.iterations;
  plan.accepted = sol.stats.accepted;
  plan.evaluations = sol.stats.evaluations;
  plan.warnings = in.warnings;
}

void NmpfcComponent::lead(Context& ctx, Memory& mem) const {
  msgs::NmpfcPlan& plan = ctx.write(plan_);
  plan = msgs::NmpfcPlan{};
  plan.robot_id = id_;
  plan.mode = msgs::FormationMode::Follow;
  plan.leader_id = id_;
  plan.status = msgs::NmpfcStatus::Leader;
  plan.stamp = ctx.time();
  mem.has_solution = false;
}

void NmpfcComponent::stop(Context& ctx, Memory& mem, const BodyCmd& previous, const StopReason& why) const {
  ctx.warn(why.what);
  const BodyCmd u = stop_command(previous, ctx.period(), config_.limits);
  ctx.publish(cmd_, to_msg(u, id_));
  mem.sent_last = true;
  mem.last = u;
  mem.has_solution = false;
  msgs::NmpfcPlan& plan = ctx.write(plan_);
  plan = msgs::NmpfcPlan{};
  plan.robot_id = id_;
  plan.status = msgs::NmpfcStatus::Stopped;
  plan.command = to_msg(u, id_);
  plan.warnings = why.bit;
  plan.stamp = ctx.time();
}

}  // namespace cohort::nmpfc
