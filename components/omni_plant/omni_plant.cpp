#include "components/omni_plant/omni_plant.h"

#include <cmath>
#include <string>

#include "components/msgs/world_reading.h"
#include "components/omni_plant/simbody_world.h"

namespace cohort {
namespace {

constexpr double kBig = 1e6;  // bound for table entries that have no natural range

// Table rows are checked for length by the loader; a short row is skipped, never read past.
bool row_ok(const std::vector<double>& row, std::size_t n) {
  return row.size() >= n;
}

int as_id(double v) {
  return static_cast<int>(std::lround(v));
}

}  // namespace

PlantRuntime::PlantRuntime() = default;
PlantRuntime::~PlantRuntime() = default;
PlantRuntime::PlantRuntime(const PlantRuntime& o)
    : world(o.world ? std::make_unique<plant::SimbodyWorld>(*o.world) : nullptr),
      last_obstacles_ns(o.last_obstacles_ns) {}
PlantRuntime& PlantRuntime::operator=(const PlantRuntime& o) {
  if (this != &o) {
    world = o.world ? std::make_unique<plant::SimbodyWorld>(*o.world) : nullptr;
    last_obstacles_ns = o.last_obstacles_ns;
  }
  return *this;
}

OmniPlant::OmniPlant(Builder& b)
    : commands_(b.input<msgs::BodyVelocity>(
          "commands", "body-frame velocity commands; per robot the newest sample of all connections is held",
          Need::Many)),
      states_(b.output<msgs::TeamStates>("states", "pose and world-frame velocity of every robot")),
      ball_(b.output<msgs::BallTruth>("ball", "the ball as simulated")),
      collisions_(
          b.output<msgs::CollisionLog>("collisions", "contacts begun so far (published when one begins)")),
      obstacles_(
          b.output<msgs::Obstacles>("obstacles", "the static disc obstacles (published every second)")),
      boxes_(b.output<msgs::Boxes>("boxes", "the static box obstacles (published every second)")),
      runtime_(b.state<PlantRuntime>("world", PlantRuntime{}, "the Simbody world, built at the first step")) {
  b.doc(
      "Simulated world (Simbody): omnidirectional robots with motor lag and acceleration limits, a ball "
      "with rolling friction B_FC, walls and static obstacles, libccd contacts and collision counting, "
      "scripted kicks, pushes, teleports and ball removals.");
  b.rate(100);
  b.feedthrough(false);
  plant::WorldSpec& s = spec_;
  const Table robots = b.table("robots")
                           .columns(4)
                           .range(-kBig, kBig)
                           .doc("robots and their poses at t = 0: [[id, x [m], y [m], theta [rad]], ...]")
                           .required();
  for (const auto& r : robots)
    if (row_ok(r, 4)) s.robots.push_back({as_id(r[0]), r[1], r[2], r[3]});
  s.robot_radius = b.real("robot_radius").unit("m").range(0.05, 2.0).doc("robot disc radius").def(0.25);
  s.robot_mass = b.real("robot_mass").unit("kg").range(0.1, 1000.0).doc("robot mass").def(10.0);
  s.motor_time_constant = b.real("motor_time_constant")
                              .unit("s")
                              .range(0.001, 5.0)
                              .doc("first-order lag from commanded to actual velocity")
                              .def(0.05);
  s.max_acceleration =
      b.real("max_acceleration").unit("m/s^2").range(0.01, 100.0).doc("linear acceleration limit").def(3.0);
  s.max_angular_acceleration = b.real("max_angular_acceleration")
                                   .unit("rad/s^2")
                                   .range(0.01, 1000.0)
                                   .doc("angular acceleration limit")
                                   .def(20.0);
  s.max_speed = b.real("max_speed")
                    .unit("m/s")
                    .range(0.01, 20.0)
                    .doc("commands are clipped to this linear speed")
                    .def(2.0);
  s.max_turn_rate = b.real("max_turn_rate")
                        .unit("rad/s")
                        .range(0.01, 100.0)
                        .doc("commands are clipped to this turn rate")
                        .def(8.0);

  s.ball_present = b.flag("ball_present").doc("whether the ball is on the field at t = 0").def(true);
  const auto bp = b.reals("ball_position")
                      .unit("m")
                      .range(-kBig, kBig)
                      .doc("[x, y] at t = 0")
                      .def(std::vector<double>{0.0, 0.0});
  const auto bv = b.reals("ball_velocity")
                      .unit("m/s")
                      .range(-100, 100)
                      .doc("[vx, vy] at t = 0")
                      .def(std::vector<double>{0.0, 0.0});
  if (bp.size() == 2)
    s.ball_x = bp[0], s.ball_y = bp[1];
  else
    b.problem("ball_position", "ball_position needs 2 numbers [x, y], got " + std::to_string(bp.size()));
  if (bv.size() == 2)
    s.ball_vx = bv[0], s.ball_vy = bv[1];
  else
    b.problem("ball_velocity", "ball_velocity needs 2 numbers [vx, vy], got " + std::to_string(bv.size()));
  s.ball_radius = b.real("ball_radius").unit("m").range(0.01, 1.0).doc("ball radius").def(0.11);
  s.ball_mass = b.real("ball_mass").unit("kg").range(0.01, 100.0).doc("ball mass").def(0.45);
  s.ball_friction =
      b.real("ball_friction")
          .range(0.01, 1.0)
          .doc("B_FC of eq. 7: the ball keeps this fraction of its speed every ball_friction_period")
          .def(0.99);
  s.ball_friction_period = b.real("ball_friction_period")
                               .unit("s")
                               .range(1e-4, 10.0)
                               .doc("the step T that ball_friction refers to")
                               .def(0.04);

  s.field_length = b.real("field_length")
                       .unit("m")
                       .range(0.5, 1000.0)
                       .doc("field size along x, centred on the origin")
                       .def(12.0);
  s.field_width = b.real("field_width")
                      .unit("m")
                      .range(0.5, 1000.0)
                      .doc("field size along y, centred on the origin")
                      .def(8.0);
  s.walls = b.flag("walls").doc("a wall around the field").def(false);
  s.wall_thickness =
      b.real("wall_thickness").unit("m").range(0.01, 10.0).doc("wall thickness, outside the field").def(0.5);
  const Table discs = b.table("obstacles")
                          .columns(3)
                          .unit("m")
                          .range(-kBig, kBig)
                          .doc("static discs [[x, y, radius], ...]")
                          .def(Table{});
  for (const msgs::Disc& d : msgs::disc_rows(b, "obstacles", discs))
    s.discs.push_back(geom::Shape::disc(d.center.x, d.center.y, d.radius));
  const Table boxes = b.table("boxes")
                          .columns(5)
                          .range(-kBig, kBig)
                          .doc("static boxes [[cx [m], cy [m], size_x [m], size_y [m], theta [rad]], ...]")
                          .def(Table{});
  for (const msgs::Box& x : msgs::box_rows(b, "boxes", boxes))
    s.boxes.push_back(geom::Shape::box(x.center.x, x.center.y, x.size_x, x.size_y, x.theta));
  if (s.discs.size() > msgs::kMaxObstacles || s.boxes.size() > msgs::kMaxObstacles)
    b.problem("obstacles", "at most " + std::to_string(msgs::kMaxObstacles) + " discs and as many boxes");
  if (s.robots.size() > msgs::kMaxRobots)
    b.problem("robots", "at most " + std::to_string(msgs::kMaxRobots) + " robots");

  s.restitution = b.real("restitution").range(0.001, 1.0).doc("normal restitution of every contact").def(0.5);
  s.substep = b.real("substep")
                  .unit("s")
                  .range(1e-4, 0.02)
                  .doc("integrator step (SemiExplicitEuler, fixed); contact stiffness follows from it")
                  .def(0.005);
  command_timeout_ = b.real("command_timeout")
                         .unit("s")
                         .range(0.0, 1e6)
                         .doc("a robot whose newest command is older than this stops (0: never)")
                         .def(0.5);

  for (const auto& r : b.table("kicks")
                           .columns(3)
                           .range(-kBig, kBig)
                           .doc("[[t [s], vx [m/s], vy [m/s]]]: add to the ball velocity")
                           .def(Table{}))
    if (row_ok(r, 3)) s.kicks.push_back({r[0], r[1], r[2]});
  for (const auto& r :
       b.table("pushes")
           .columns(5)
           .range(-kBig, kBig)
           .doc("[[t_start [s], t_end [s], body (0 ball), fx [N], fy [N]]]: world-frame force")
           .def(Table{}))
    if (row_ok(r, 5)) s.pushes.push_back({r[0], r[1], as_id(r[2]), r[3], r[4]});
  for (const auto& r : b.table("teleports")
                           .columns(5)
                           .range(-kBig, kBig)
                           .doc("[[t [s], body (0 ball), x [m], y [m], theta [rad]]]: place at rest")
                           .def(Table{}))
    if (row_ok(r, 5)) s.teleports.push_back({r[0], as_id(r[1]), r[2], r[3], r[4]});
  for (const auto& r : b.table("ball_removals")
                           .columns(4)
                           .range(-kBig, kBig)
                           .doc("[[t_remove [s], t_reinsert [s], x [m], y [m]]]: off the field, back at rest "
                                "at (x, y) (never if t_reinsert <= t_remove)")
                           .def(Table{}))
    if (row_ok(r, 4)) s.ball_removals.push_back({r[0], r[1], r[2], r[3]});

  for (const auto& p : s.problems()) b.problem(p.param, p.message);
  valid_ = b.problems().empty();
}

void OmniPlant::read_commands(Context& ctx, plant::SimbodyWorld& w) const {
  const std::size_t n = spec_.robots.size();
  struct Best {
    const msgs::BodyVelocity* cmd = nullptr;
    std::int64_t stamp = 0;
    std::uint64_t seq = 0;
  };
  Best best[msgs::kMaxRobots];
  const std::size_t conns = ctx.count(commands_);
  for (std::size_t k = 0; k < conns; ++k) {
    const Sample<msgs::BodyVelocity> smp = ctx.sample(commands_, k);
    if (!smp) continue;
    const int i = spec_.robot_index(smp.value->id);
    if (i < 0) {
      ctx.warn("command for a robot id the plant does not have");
      continue;
    }
    Best& b = best[i];
    if (!b.cmd || smp.stamp_ns > b.stamp || (smp.stamp_ns == b.stamp && smp.seq >= b.seq))
      b = {smp.value, smp.stamp_ns, smp.seq};
  }
  const std::int64_t timeout_ns = static_cast<std::int64_t>(std::llround(command_timeout_ * 1e9));
  for (std::size_t i = 0; i < n; ++i) {
    const msgs::BodyVelocity* c = best[i].cmd;
    if (c && !(std::isfinite(c->v) && std::isfinite(c->vn) && std::isfinite(c->w))) {
      ctx.warn("non-finite velocity command ignored");
      c = nullptr;
    }
    if (c && timeout_ns > 0 && ctx.time_ns() - best[i].stamp > timeout_ns) {
      ctx.warn("velocity command timed out: robot stopped");
      c = nullptr;
    }
    if (c)
      w.set_command(i, c->v, c->vn, c->w);
    else
      w.set_command(i, 0, 0, 0);
  }
}

void OmniPlant::publish(Context& ctx, const plant::SimbodyWorld& w, PlantRuntime& rt) const {
  const double t = ctx.time();
  msgs::TeamStates& team = ctx.write(states_);
  team.robots.clear();
  for (std::size_t i = 0; i < w.num_robots(); ++i) {
    const plant::BodyState b = w.robot(i);
    msgs::RobotState r;
    r.id = spec_.robots[i].id;
    r.pose = {b.x, b.y, b.theta};
    r.velocity = {b.vx, b.vy, b.w};
    r.stamp = t;
    team.robots.push_back(r);
  }
  msgs::BallTruth& ball = ctx.write(ball_);
  const plant::BodyState bb = w.ball();
  ball.present = w.ball_present();
  ball.position = {bb.x, bb.y};
  ball.velocity = {bb.vx, bb.vy};
  ball.stamp = t;

  const auto& begun = w.collisions_begun();
  if (ctx.step_index() == 0 || !begun.empty()) {
    msgs::CollisionLog& log = ctx.write(collisions_);
    log.total = static_cast<std::uint32_t>(w.collisions_total());
    for (const auto& e : begun) {
      if (log.recent.full()) {  // keep the newest: drop the oldest
        for (std::size_t k = 1; k < log.recent.size(); ++k) log.recent[k - 1] = log.recent[k];
        --log.recent.count;
      }
      log.recent.push_back({e.a, e.b, e.time, e.distance});
    }
  }
  if (ctx.step_index() == 0 || ctx.time_ns() - rt.last_obstacles_ns >= 1'000'000'000) {
    rt.last_obstacles_ns = ctx.time_ns();
    msgs::Obstacles& obs = ctx.write(obstacles_);
    obs.discs.clear();
    for (const auto& d : spec_.discs) obs.discs.push_back({{d.x, d.y}, d.a});
    msgs::Boxes& boxes = ctx.write(boxes_);
    boxes.items.clear();
    for (const auto& bx : spec_.boxes) boxes.items.push_back({{bx.x, bx.y}, 2 * bx.a, 2 * bx.b, bx.theta});
  }
}

void OmniPlant::step(Context& ctx) const {
  if (!valid_) {
    ctx.warn("omni_plant has invalid parameters and does nothing");
    return;
  }
  PlantRuntime& rt = ctx.state(runtime_);
  if (!rt.world) rt.world = std::make_unique<plant::SimbodyWorld>(spec_);
  plant::SimbodyWorld& w = *rt.world;
  if (ctx.time() < w.time()) {
    ctx.warn("omni_plant stepped backwards in time: step ignored");
    return;
  }
  read_commands(ctx, w);
  w.advance_to(ctx.time());
  publish(ctx, w, rt);
}

}  // namespace cohort
