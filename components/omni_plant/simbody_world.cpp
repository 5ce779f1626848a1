// Compiled with -UNDEBUG: see simbody_world.h.
#include "components/omni_plant/simbody_world.h"

#include <Simbody.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace cohort::plant {
namespace {

using SimTK::MobilizedBody;
using SimTK::SpatialVec;
using SimTK::State;
using SimTK::Vec3;

constexpr double kPi = 3.14159265358979323846;
// A contact ends only once the gap exceeds this, so that a robot that bounces and pushes again
// is one collision, not many [m].
constexpr double kSeparationGap = 0.01;
// Contacts are looked for at least every this many integrator steps; a contact lasts about 8.
constexpr int kStepsPerContactCheck = 2;

double wrap(double a) {
  a = std::remainder(a, 2 * kPi);
  return a <= -kPi ? a + 2 * kPi : a;
}

// Stiffness and damping of one kind of contact.
struct ContactLaw {
  double k = 0;  // [N/m]
  double c = 0;  // [N s/m]
};

// A contact lasts about eight integrator steps (half an undamped period), whatever the masses:
// explicit integration stays stable and penetration stays near v / omega (about 1 cm at 1 m/s
// with 5 ms steps). Damping gives the requested restitution.
ContactLaw contact_law(double m_eff, double step, double restitution) {
  const double omega = kPi / (8 * step);
  const double le = std::log(std::clamp(restitution, 1e-3, 1.0));
  const double zeta = -le / std::sqrt(kPi * kPi + le * le);
  return {m_eff * omega * omega, 2 * zeta * m_eff * omega};
}

enum class EventKind { BallRemove, BallReinsert, Teleport, PushOff, PushOn, Kick };

struct Event {
  double t = 0;
  EventKind kind = EventKind::Kick;
  std::size_t index = 0;
};

}  // namespace

// Layout of the discrete "inputs" variable: [3 per robot: v, vn, w (body frame)]
// [2 per body, robots then ball: push force fx, fy] [ball present flag].
struct SimbodyWorld::Impl {
  WorldSpec spec;
  std::vector<geom::Shape> statics;
  std::size_t n = 0;  // robots
  double robot_inertia = 0;
  double ball_decay = 0;
  ContactLaw robot_robot, robot_ball, robot_static, ball_static;

  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  SimTK::GeneralForceSubsystem forces{system};
  std::vector<MobilizedBody::Planar> bodies;  // robots, then the ball
  std::vector<int> first_q, first_u;          // where each body's q and u start
  SimTK::DiscreteVariableIndex inputs_index;
  std::unique_ptr<SimTK::SemiExplicitEulerIntegrator> integ;

  std::vector<Event> events;
  std::size_t next_event = 0;
  std::vector<char> touching;  // per pair, in the order of for_each_pair
  std::vector<CollisionEvent> begun;
  std::uint64_t total = 0;

  explicit Impl(const WorldSpec& s);
  std::size_t push_slot(std::size_t body) const { return 3 * n + 2 * body; }
  std::size_t present_slot() const { return 3 * n + 2 * (n + 1); }
  const SimTK::Vector& inputs(const State& s) const {
    return SimTK::Value<SimTK::Vector>::downcast(forces.getDiscreteVariable(s, inputs_index)).get();
  }
  SimTK::Vector& upd_inputs(State& s) const {
    return SimTK::Value<SimTK::Vector>::updDowncast(forces.updDiscreteVariable(s, inputs_index)).upd();
  }
  bool present(const State& s) const { return inputs(s)[present_slot()] != 0; }
  // Reads the state vectors directly (MobilizedBody::getOneQ looks the body up every call):
  // q = (theta, x, y) and u = (w, vx, vy) of body i start at first_q[i] and first_u[i].
  BodyState body(const State& s, std::size_t i) const {
    const SimTK::Vector& q = s.getQ();
    const SimTK::Vector& u = s.getU();
    const int iq = first_q[i], iu = first_u[i];
    return {q[iq + 1], q[iq + 2], wrap(q[iq]), u[iu + 1], u[iu + 2], u[iu]};
  }
  double radius(std::size_t i) const { return i < n ? spec.robot_radius : spec.ball_radius; }
  geom::Shape shape(const State& s, std::size_t i) const {
    const SimTK::Vector& q = s.getQ();
    return geom::Shape::disc(q[first_q[i] + 1], q[first_q[i] + 2], radius(i));
  }
  int id_of(std::size_t i) const { return i < n ? spec.robots[i].id : 0; }
  // Calls f(i, j, law) for every pair of moving bodies i < j (j == n is the ball), then
  // f(i, n + 1 + k, law) for every moving body i and static shape k; skips the ball when it is
  // off the field (its pairs still count, so that pair indices stay fixed).
  template <class F>
  void for_each_pair(bool ball_on, F&& f) const {
    std::size_t pair = 0;
    for (std::size_t i = 0; i <= n; ++i)
      for (std::size_t j = i + 1; j <= n; ++j, ++pair)
        if (j < n || ball_on) f(pair, i, j, j < n ? robot_robot : robot_ball);
    for (std::size_t i = 0; i <= n; ++i)
      for (std::size_t k = 0; k < statics.size(); ++k, ++pair)
        if (i < n || ball_on) f(pair, i, n + 1 + k, i < n ? robot_static : ball_static);
  }
  std::size_t num_pairs() const { return (n + 1) * n / 2 + (n + 1) * statics.size(); }

  void step_to(double t);
  void apply_due_events();
  void detect_contacts();
};

namespace {

// Motors, friction, pushes and contacts: every force in the world, from one place.
class WorldForces : public SimTK::Force::Custom::Implementation {
 public:
  explicit WorldForces(const SimbodyWorld::Impl& w) : w_(w) {}

  void realizeTopology(State& s) const override {
    const std::size_t n = w_.n;
    SimTK::Vector init(static_cast<int>(3 * n + 2 * (n + 1) + 1), 0.0);
    init[static_cast<int>(w_.present_slot())] = w_.spec.ball_present ? 1.0 : 0.0;
    const_cast<SimbodyWorld::Impl&>(w_).inputs_index =
        w_.forces.allocateDiscreteVariable(s, SimTK::Stage::Dynamics, new SimTK::Value<SimTK::Vector>(init));
  }

  void calcForce(const State& s, SimTK::Vector_<SpatialVec>& body_forces, SimTK::Vector_<Vec3>&,
                 SimTK::Vector&) const override {
    const WorldSpec& spec = w_.spec;
    const SimTK::Vector& in = w_.inputs(s);
    const std::size_t n = w_.n;
    const bool ball_on = in[static_cast<int>(w_.present_slot())] != 0;
    std::vector<Vec3>& f = forces_;  // (fx, fy, torque) per body
    std::vector<BodyState>& b = bodies_;
    f.assign(n + 1, Vec3(0));
    b.resize(n + 1);
    for (std::size_t i = 0; i <= n; ++i) b[i] = w_.body(s, i);

    const double m = spec.robot_mass;
    const double tau = spec.motor_time_constant;
    for (std::size_t i = 0; i < n; ++i) {
      double v = in[static_cast<int>(3 * i)];
      double vn = in[static_cast<int>(3 * i + 1)];
      const double sp = std::sqrt(v * v + vn * vn);
      if (sp > spec.max_speed) {
        v *= spec.max_speed / sp;
        vn *= spec.max_speed / sp;
      }
      const double wc = std::clamp(in[static_cast<int>(3 * i + 2)], -spec.max_turn_rate, spec.max_turn_rate);
      const double c = std::cos(b[i].theta), sn = std::sin(b[i].theta);
      double ax = (c * v - sn * vn - b[i].vx) / tau;
      double ay = (sn * v + c * vn - b[i].vy) / tau;
      const double a = std::sqrt(ax * ax + ay * ay);
      if (a > spec.max_acceleration) {
        ax *= spec.max_acceleration / a;
        ay *= spec.max_acceleration / a;
      }
      const double alpha =
          std::clamp((wc - b[i].w) / tau, -spec.max_angular_acceleration, spec.max_angular_acceleration);
      f[i] += Vec3(m * ax, m * ay, w_.robot_inertia * alpha);
    }
    if (ball_on) {
      const double k = -spec.ball_mass * w_.ball_decay;
      f[n] += Vec3(k * b[n].vx, k * b[n].vy, 0);
    }
    for (std::size_t i = 0; i <= n; ++i) {
      if (i == n && !ball_on) continue;
      f[i] += Vec3(in[static_cast<int>(w_.push_slot(i))], in[static_cast<int>(w_.push_slot(i) + 1)], 0);
    }

    // Contacts: frictionless, so every force acts along the normal through the disc centres.
    w_.for_each_pair(ball_on, [&](std::size_t, std::size_t i, std::size_t j, const ContactLaw& law) {
      const geom::Shape sa = geom::Shape::disc(b[i].x, b[i].y, w_.radius(i));
      const bool moving_b = j <= n;
      const geom::Shape sb =
          moving_b ? geom::Shape::disc(b[j].x, b[j].y, w_.radius(j)) : w_.statics[j - n - 1];
      const auto c = geom::penetration(sb, sa);  // normal from b towards a
      if (!c) return;
      double rel = b[i].vx * c->nx + b[i].vy * c->ny;  // separating speed of a from b
      if (moving_b) rel -= b[j].vx * c->nx + b[j].vy * c->ny;
      const double fn = std::max(0.0, law.k * c->depth - law.c * rel);
      f[i] += Vec3(fn * c->nx, fn * c->ny, 0);
      if (moving_b) f[j] -= Vec3(fn * c->nx, fn * c->ny, 0);
    });

    for (std::size_t i = 0; i <= n; ++i)
      w_.bodies[i].applyBodyForce(s, SpatialVec(Vec3(0, 0, f[i][2]), Vec3(f[i][0], f[i][1], 0)), body_forces);
  }

  SimTK::Real calcPotentialEnergy(const State&) const override { return 0; }

 private:
  const SimbodyWorld::Impl& w_;
  mutable std::vector<Vec3> forces_;  // scratch, to avoid allocating every step
  mutable std::vector<BodyState> bodies_;
};

}  // namespace

SimbodyWorld::Impl::Impl(const WorldSpec& s) : spec(s), statics(s.static_shapes()), n(s.robots.size()) {
  robot_inertia = 0.5 * spec.robot_mass * spec.robot_radius * spec.robot_radius;
  ball_decay = spec.ball_decay_rate();
  const double h = spec.substep;
  const double e = spec.restitution;
  robot_robot = contact_law(0.5 * spec.robot_mass, h, e);
  robot_ball = contact_law(spec.robot_mass * spec.ball_mass / (spec.robot_mass + spec.ball_mass), h, e);
  robot_static = contact_law(spec.robot_mass, h, e);
  ball_static = contact_law(spec.ball_mass, h, e);

  using SimTK::Body;
  using SimTK::MassProperties;
  using SimTK::Transform;
  using SimTK::UnitInertia;
  for (std::size_t i = 0; i <= n; ++i) {
    const bool is_ball = i == n;
    const double mass = is_ball ? spec.ball_mass : spec.robot_mass;
    const double r = is_ball ? spec.ball_radius : spec.robot_radius;
    const UnitInertia gyr = is_ball ? UnitInertia::sphere(r) : UnitInertia::cylinderAlongZ(r, 0.5 * r);
    Body::Rigid body(MassProperties(mass, Vec3(0), gyr));
    bodies.emplace_back(matter.Ground(), Transform(), body, Transform());
  }
  SimTK::Force::Custom(forces, new WorldForces(*this));
  State st = system.realizeTopology();
  for (std::size_t i = 0; i < n; ++i) {
    const RobotInit& r = spec.robots[i];
    bodies[i].setOneQ(st, 0, r.theta);
    bodies[i].setOneQ(st, 1, r.x);
    bodies[i].setOneQ(st, 2, r.y);
  }
  bodies[n].setOneQ(st, 1, spec.ball_x);
  bodies[n].setOneQ(st, 2, spec.ball_y);
  bodies[n].setOneU(st, 1, spec.ball_present ? spec.ball_vx : 0.0);
  bodies[n].setOneU(st, 2, spec.ball_present ? spec.ball_vy : 0.0);
  for (const auto& b : bodies) {
    first_q.push_back(static_cast<int>(b.getFirstQIndex(st)));
    first_u.push_back(static_cast<int>(b.getFirstUIndex(st)));
  }
  integ = std::make_unique<SimTK::SemiExplicitEulerIntegrator>(system, spec.substep);
  integ->setAllowInterpolation(false);
  integ->initialize(st);

  for (std::size_t i = 0; i < spec.kicks.size(); ++i) events.push_back({spec.kicks[i].t, EventKind::Kick, i});
  for (std::size_t i = 0; i < spec.pushes.size(); ++i) {
    events.push_back({spec.pushes[i].t_start, EventKind::PushOn, i});
    events.push_back({spec.pushes[i].t_end, EventKind::PushOff, i});
  }
  for (std::size_t i = 0; i < spec.teleports.size(); ++i)
    events.push_back({spec.teleports[i].t, EventKind::Teleport, i});
  for (std::size_t i = 0; i < spec.ball_removals.size(); ++i) {
    const BallRemoval& r = spec.ball_removals[i];
    events.push_back({r.t_remove, EventKind::BallRemove, i});
    if (r.t_reinsert > r.t_remove) events.push_back({r.t_reinsert, EventKind::BallReinsert, i});
  }
  // At equal times: removals and reinsertions first, then teleports, then forces; file order
  // within a kind. A push that ends when another starts is off before the other is on.
  std::stable_sort(events.begin(), events.end(), [](const Event& a, const Event& b) {
    return a.t != b.t ? a.t < b.t : static_cast<int>(a.kind) < static_cast<int>(b.kind);
  });
  touching.assign(num_pairs(), 0);
}

void SimbodyWorld::Impl::step_to(double t) {
  // After a reinitialisation the integrator reports the start of an interval without moving.
  while (integ->getTime() < t - 1e-12) integ->stepTo(t);
}

void SimbodyWorld::Impl::apply_due_events() {
  const double now = integ->getTime();
  bool changed = false;
  while (next_event < events.size() && events[next_event].t <= now + 1e-12) {
    const Event& e = events[next_event++];
    State& s = integ->updAdvancedState();
    SimTK::Vector& in = upd_inputs(s);
    const auto index_of = [&](int body) {
      return body == 0 ? n : static_cast<std::size_t>(spec.robot_index(body));
    };
    switch (e.kind) {
      case EventKind::Kick:
        if (in[static_cast<int>(present_slot())] != 0) {
          bodies[n].setOneU(s, 1, bodies[n].getOneU(s, 1) + spec.kicks[e.index].vx);
          bodies[n].setOneU(s, 2, bodies[n].getOneU(s, 2) + spec.kicks[e.index].vy);
        }
        break;
      case EventKind::PushOn:
      case EventKind::PushOff: {
        const Push& p = spec.pushes[e.index];
        const double sign = e.kind == EventKind::PushOn ? 1.0 : -1.0;
        const int k = static_cast<int>(push_slot(index_of(p.body)));
        in[k] += sign * p.fx;
        in[k + 1] += sign * p.fy;
        break;
      }
      case EventKind::Teleport: {
        const Teleport& tp = spec.teleports[e.index];
        const std::size_t i = index_of(tp.body);
        bodies[i].setOneQ(s, 0, i == n ? 0.0 : tp.theta);
        bodies[i].setOneQ(s, 1, tp.x);
        bodies[i].setOneQ(s, 2, tp.y);
        for (int k = 0; k < 3; ++k) bodies[i].setOneU(s, k, 0.0);
        break;
      }
      case EventKind::BallRemove:
        in[static_cast<int>(present_slot())] = 0;
        for (int k = 0; k < 3; ++k) bodies[n].setOneU(s, k, 0.0);
        break;
      case EventKind::BallReinsert: {
        const BallRemoval& r = spec.ball_removals[e.index];
        in[static_cast<int>(present_slot())] = 1;
        bodies[n].setOneQ(s, 1, r.x);
        bodies[n].setOneQ(s, 2, r.y);
        for (int k = 0; k < 3; ++k) bodies[n].setOneU(s, k, 0.0);
        break;
      }
    }
    changed = true;
  }
  if (changed) integ->reinitialize(SimTK::Stage::Position, false);
}

void SimbodyWorld::Impl::detect_contacts() {
  const State& s = integ->getState();
  const bool ball_on = present(s);
  if (!ball_on)  // the ball left the field: none of its contacts goes on
    for_each_pair(true, [&](std::size_t pair, std::size_t i, std::size_t j, const ContactLaw&) {
      if (i == n || j == n) touching[pair] = 0;
    });
  for_each_pair(ball_on, [&](std::size_t pair, std::size_t i, std::size_t j, const ContactLaw&) {
    geom::Shape a = shape(s, i);
    const bool moving_b = j <= n;
    const geom::Shape b = moving_b ? shape(s, j) : statics[j - n - 1];
    if (touching[pair]) a.a += kSeparationGap;  // still in contact until clearly apart
    const bool now = geom::intersects(a, b);
    if (now && !touching[pair]) {
      CollisionEvent c;
      c.a = id_of(i);
      c.b = moving_b ? id_of(j) : -static_cast<int>(j - n);
      c.time = integ->getTime();
      c.distance = std::hypot(a.cx() - b.cx(), a.cy() - b.cy());
      begun.push_back(c);
      ++total;
    }
    touching[pair] = now ? 1 : 0;
  });
}

SimbodyWorld::SimbodyWorld(const WorldSpec& spec) {
  const auto problems = spec.problems();
  if (!problems.empty())
    throw std::invalid_argument("omni_plant: " + problems.front().param + ": " + problems.front().message);
  impl_ = std::make_unique<Impl>(spec);
}

SimbodyWorld::SimbodyWorld(const SimbodyWorld& other) : impl_(std::make_unique<Impl>(other.impl_->spec)) {
  Impl& me = *impl_;
  const Impl& o = *other.impl_;
  State s = me.integ->getState();
  const State& os = o.integ->getState();
  s.setTime(os.getTime());
  s.updQ() = os.getQ();
  s.updU() = os.getU();
  me.upd_inputs(s) = o.inputs(os);
  me.integ->initialize(s);
  me.next_event = o.next_event;
  me.touching = o.touching;
  me.begun = o.begun;
  me.total = o.total;
}

SimbodyWorld::~SimbodyWorld() = default;

const WorldSpec& SimbodyWorld::spec() const {
  return impl_->spec;
}

void SimbodyWorld::set_command(std::size_t i, double v, double vn, double w) {
  Impl& m = *impl_;
  if (i >= m.n) throw std::out_of_range("omni_plant: no robot index " + std::to_string(i));
  const SimTK::Vector& cur = m.inputs(m.integ->getState());
  const int k = static_cast<int>(3 * i);
  if (cur[k] == v && cur[k + 1] == vn && cur[k + 2] == w) return;  // keep the cached forces
  SimTK::Vector& in = m.upd_inputs(m.integ->updAdvancedState());
  in[k] = v;
  in[k + 1] = vn;
  in[k + 2] = w;
}

void SimbodyWorld::advance_to(double t) {
  Impl& m = *impl_;
  m.begun.clear();
  if (t < m.integ->getTime() - 1e-12)
    throw std::invalid_argument("omni_plant: time went backwards to " + std::to_string(t));
  for (;;) {
    m.apply_due_events();
    const double now = m.integ->getTime();
    if (now >= t - 1e-12) break;
    double target = std::min(t, now + kStepsPerContactCheck * m.spec.substep);
    if (m.next_event < m.events.size()) target = std::min(target, m.events[m.next_event].t);
    m.step_to(target);
    if (target < t - 1e-12) m.detect_contacts();
  }
  m.detect_contacts();
}

double SimbodyWorld::time() const {
  return impl_->integ->getTime();
}
std::size_t SimbodyWorld::num_robots() const {
  return impl_->n;
}
BodyState SimbodyWorld::robot(std::size_t i) const {
  return impl_->body(impl_->integ->getState(), i);
}
BodyState SimbodyWorld::ball() const {
  return impl_->body(impl_->integ->getState(), impl_->n);
}
bool SimbodyWorld::ball_present() const {
  return impl_->present(impl_->integ->getState());
}
const std::vector<CollisionEvent>& SimbodyWorld::collisions_begun() const {
  return impl_->begun;
}
std::uint64_t SimbodyWorld::collisions_total() const {
  return impl_->total;
}
std::uint64_t SimbodyWorld::steps() const {
  return static_cast<std::uint64_t>(impl_->integ->getNumStepsTaken());
}

}  // namespace cohort::plant
