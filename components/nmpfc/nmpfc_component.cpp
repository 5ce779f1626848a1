#include "components/nmpfc/nmpfc_component.h"

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "components/msgs/world_reading.h"
#include "components/nmpfc/limits.h"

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

template <class E>
E choose(const std::string& v, const char* a, E ea, E eb) {
  return v == a ? ea : eb;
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

  id_ = static_cast<std::int32_t>(b.integer("id", std::nullopt, 0, 1000000, "own robot id"));
  p_val_ =
      b.real("p_val", 0.0, "", -1, 1, "P_val of (18d): -1 behind the moving target, 0 beside, 1 in front");
  p_val_follow_ =
      b.real("p_val_follow", 1.0, "", -1, 1, "P_val of (19c): 1 behind the leader, 0 beside, -1 ahead of it");
  use_detour_ = b.flag("detour", true,
                       "in Track mode, while the `detour` input is active, head for its waypoint (README)");

  CostSettings& c = config_.cost;
  Weights& w = c.w;
  c.d_val = b.real("d_val", 1.2, "m", 0, 100, "D_val: distance kept to the target or leader");
  c.d_m = b.real("d_m", 1.5, "m", 1e-3, 100, "D_M: mates closer than this cost (18e)");
  c.d_o = b.real("d_o", 1.5, "m", 1e-3, 100, "D_O: obstacle edges closer than this cost (18f)");
  c.d_close =
      b.real("d_close", 0.8, "m", 1e-3, 100, "mates' centres closer than this cost lambda_close more");
  c.d_close_o =
      b.real("d_close_o", 0.55, "m", 1e-3, 100, "obstacle edges closer than this cost lambda_close more");
  c.d_wall = b.real("d_wall", 0.7, "m", 1e-3, 100, "walls closer than this cost (18f)/(19e) (README)");
  w.a = b.real("lambda_a", 300, "", 0, 1e12, "(18a) weight, per determinant of the ideal formation (README)");
  w.l0 = b.real("lambda_0", 505, "1/m", 0, 1e12, "(18b)/(19a) distance, Table 1");
  w.l1 = b.real("lambda_1", 918, "1/rad", 0, 1e12, "(18c)/(19b) facing, Table 1");
  w.l2 = b.real("lambda_2", 297, "", 0, 1e12, "(18d)/(19c) position relative to the velocity, Table 1");
  w.l3 = b.real("lambda_3", 510, "", 0, 1e12, "(18e)/(19d) mates, Table 1");
  w.l4 = b.real("lambda_4", 500, "", 0, 1e12, "(18f)/(19e) obstacles, Table 1");
  w.l5 = b.real("lambda_5", 5.0, "s/m", 0, 1e12, "(18g)/(19f) change of control, Table 1");
  w.rest = b.real("lambda_rest", 20, "s/m", 0, 1e12, "rest term: velocity relative to the target (README)");
  w.close = b.real("lambda_close", 2000, "", 0, 1e12, "close zone inside d_close / d_close_o (README)");
  w.spread = b.real("lambda_spread", 300, "", 0, 1e12, "spread term: the team's mean unit bearing (README)");
  c.n1 = static_cast<int>(b.integer("n1", 1, 1, kMaxHorizon, "N1: first predicted step that costs"));
  c.np = static_cast<int>(b.integer("np", 7, 1, kMaxHorizon, "Np: prediction horizon [steps]"));
  c.nc = static_cast<int>(b.integer("nc", 2, 1, kMaxControls, "Nc: control horizon [moves]"));
  c.T = b.real("T", 0.1, "s", 1e-3, 10, "prediction step");
  c.k1 = b.real("k1", 0.01, "", 1e-12, 1e6, "K1 of eq. 17 (= Ka)");
  c.k2 = b.real("k2", 0.0012, "m", 1e-12, 1e6, "K2 of eq. 17 (= Kb + Ka Kb)");
  c.b_fc = b.real("b_fc", 1.0, "", 0, 1, "ball friction per prediction step, eq. 7 (1 = constant velocity)");
  c.still_speed =
      b.real("still_speed", 0.1, "m/s", 0, 100,
             "target (leader) speed below which it counts as still in (18d)/(19c) and the rest term");
  c.moving_speed = b.real("moving_speed", 0.3, "m/s", 0, 100,
                          "target (leader) speed from which (18d)/(19c) and the rest term count it fully");
  if (c.moving_speed < c.still_speed) b.problem("moving_speed", "moving_speed must be >= still_speed");
  c.smoothing = b.real("smoothing", 0, "", 0, 1, "epsilon smoothing every 1-norm (0 = exact)");
  c.facing = choose(b.text("facing", "predicted", {"predicted", "current"},
                           "heading in (18c)/(19b): predicted theta(k+i) or the printed theta(k)"),
                    "current", Facing::Current, Facing::Predicted);
  c.proximity = choose(b.text("proximity", "one_sided", {"one_sided", "literal"},
                              "(18e-f): max(1 - d/D, 0) or the printed max(|1 - d/D|, 0)"),
                       "literal", Proximity::Literal, Proximity::OneSided);
  c.merge = choose(b.text("merge", "information", {"information", "intersection"},
                          "(18a) merge: information sum (paper) or covariance intersection"),
                   "intersection", Merge::Intersection, Merge::Information);
  {
    const std::string u = b.text("uncertainty", "outside", {"outside", "ranges", "bearings"},
                                 "(18a): eq. 17 at the distance but not inside D_val, at the distance "
                                 "(printed), or at D_val on each line of sight");
    c.uncertainty = u == "ranges"     ? Uncertainty::Ranges
                    : u == "bearings" ? Uncertainty::Bearings
                                      : Uncertainty::Outside;
  }
  Limits& l = config_.limits;
  l.v_max = b.real("v_max", 1.5, "m/s", 1e-3, 100, "speed limit |(v, vn)| (paper: 1.5 simulation, 0.7 real)");
  l.w_max = b.real("w_max", 3.0, "rad/s", 1e-3, 100, "turn-rate limit");
  l.a_max = b.real("a_max", 2.0, "m/s^2", 1e-3, 1000, "translational acceleration limit");
  l.alpha_max = b.real("alpha_max", 12.0, "rad/s^2", 1e-3, 1000, "angular acceleration limit");
  RpropParams& r = config_.rprop;
  r.iterations =
      static_cast<int>(b.integer("iterations", 100, 0, 100000, "most RPROP iterations (paper: 20)"));
  r.eta_plus = b.real("rprop_eta_plus", 1.2, "", 1.0001, 10, "RPROP step growth");
  r.eta_minus = b.real("rprop_eta_minus", 0.5, "", 1e-3, 0.9999, "RPROP step shrink");
  r.step0_v = b.real("rprop_step0_v", 0.1, "m/s", 1e-9, 100, "first step of the speed coordinates");
  r.step0_w = b.real("rprop_step0_w", 0.2, "rad/s", 1e-9, 100, "first step of the turn-rate coordinate");
  r.tol = b.real("rprop_tol", 1e-5, "", 0, 1, "stop when every step is below this");
  config_.coordinates =
      choose(b.text("coordinates", "target", {"target", "body"},
                    "RPROP coordinates: target-centred (radial, tangential, relative turn) or body"),
             "body", Coordinates::Body, Coordinates::Target);
  config_.gradient = choose(b.text("gradient", "exact", {"exact", "central"},
                                   "exact (reverse-mode) gradient or central differences"),
                            "central", Gradient::CentralDifference, Gradient::Exact);
  config_.symmetry_break =
      b.flag("symmetry_break", true,
             "a robot blocked by a nearer mate passes it on the left when exactly symmetric");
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
  if (mode && mode->mode == msgs::FormationMode::Follow && mode->leader_id == id_) return lead(ctx, mem);

  StepInput in;
  // Until we know better, braking starts from the last command we sent (or rest).
  in.previous = sent_before ? mem.last : BodyCmd{};
  if (const std::optional<StopReason> why = read(ctx, mode, sent_before, in))
    return stop(ctx, mem, in.previous, *why);
  const Config c = config_for(in);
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
  in.follow = mode && mode->mode == msgs::FormationMode::Follow;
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

Config NmpfcComponent::config_for(const StepInput& in) const {
  Config c = config_;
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
