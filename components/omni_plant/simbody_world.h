// The simulated world: omnidirectional robots and a ball on planar mobilizers in Simbody, with
// motor lag, acceleration limits, rolling friction, penalty contacts found by libccd, and the
// scripted events of its WorldSpec.
//
// Every Simbody include stays in simbody_world.cpp, which is compiled with -UNDEBUG (Debian's
// libSimTKcommon is built without NDEBUG and its State changes layout under NDEBUG).
//
// Integration: Simbody's SemiExplicitEuler with a fixed step (WorldSpec::substep). It is the
// cheapest integrator Simbody offers (one realisation per step, no error estimate), and the
// dynamics here are first order with smooth contact forces, so a fixed step of a tenth of the
// motor time constant is accurate enough. Contact stiffness is derived from the step so that a
// contact lasts about eight steps, which keeps the explicit integration stable for every mass
// ratio; damping follows the requested restitution, which the discrete contact reproduces only
// to about +-0.1 (it depends on where within a step the contact begins). Contacts are
// frictionless. A collision is a contact that begins after the pair was more than 1 cm apart;
// they are looked for every two steps and at every advance_to. Commands are held in a Dynamics-stage discrete
// variable: changing them invalidates the cached forces without restarting the integrator.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "components/omni_plant/world_spec.h"

namespace cohort::plant {

/// Pose and world-frame velocity of one body.
struct BodyState {
  double x = 0, y = 0;    ///< [m]
  double theta = 0;       ///< heading in (-pi, pi] [rad]
  double vx = 0, vy = 0;  ///< [m/s]
  double w = 0;           ///< [rad/s]
};

/// A contact that began between two bodies.
struct CollisionEvent {
  int a = 0;            ///< robot id, or 0 for the ball
  int b = 0;            ///< robot id, 0 for the ball, or -(k+1) for static shape k
  double time = 0;      ///< [s]
  double distance = 0;  ///< centre distance when it began [m]
};

class SimbodyWorld {
 public:
  /// Builds the world at t = 0. The spec must have no problems (WorldSpec::problems()).
  explicit SimbodyWorld(const WorldSpec& spec);
  /// A world in the same state as `other`, with its own Simbody system.
  SimbodyWorld(const SimbodyWorld& other);
  SimbodyWorld& operator=(const SimbodyWorld&) = delete;
  ~SimbodyWorld();

  const WorldSpec& spec() const;
  /// Holds a body-frame velocity command for robot index i until the next call.
  void set_command(std::size_t i, double v, double vn, double w);
  /// Integrates from time() to t [s] with the held commands, applying the scripted events that
  /// fall in (time(), t] (and those at t = 0 on the first call), then looks for new contacts.
  void advance_to(double t);

  double time() const;
  std::size_t num_robots() const;
  BodyState robot(std::size_t i) const;
  BodyState ball() const;
  bool ball_present() const;
  /// Contacts that began during the last advance_to.
  const std::vector<CollisionEvent>& collisions_begun() const;
  /// Contacts begun since t = 0.
  std::uint64_t collisions_total() const;
  /// Integrator steps taken since t = 0.
  std::uint64_t steps() const;

  /// The Simbody side, defined in simbody_world.cpp (public only so that its force element can name it).
  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace cohort::plant
