// omni_plant: the simulated world as a component (see simbody_world.h for the physics).
//
// Inputs: `commands`, body-frame velocity commands from any number of controllers; for each
// robot the newest sample among all connections is held (several controllers may serve one
// robot, only the active one publishes). Outputs: team states, ball truth, collisions, and the
// static obstacles (discs and boxes) for whoever needs to know them.
//
// No direct feedthrough: a step at t integrates from the previous step to t with the commands
// held so far, applies the scripted events that fall in that interval, and then publishes.
//
// Scripted events, each a table with one row per event (times [s], velocities [m/s],
// forces [N]; body 0 is the ball, otherwise a robot id):
//   kicks:         [t, vx, vy]                    adds (vx, vy) to the ball's velocity at t
//   pushes:        [t_start, t_end, body, fx, fy] constant world-frame force while t_start <= t < t_end
//   teleports:     [t, body, x, y, theta]         puts the body at the pose, at rest
//   ball_removals: [t_remove, t_reinsert, x, y]   takes the ball off the field; puts it back at
//                                                 rest at (x, y) at t_reinsert (never if
//                                                 t_reinsert <= t_remove)
// Collision ids: robot id, 0 for the ball, -(k+1) for static shape k, counting the `obstacles`
// discs first, then the `boxes`, then the four walls (north, south, east, west).
#pragma once

#include <memory>

#include "components/msgs/boxes.h"
#include "components/msgs/robot.h"
#include "components/msgs/target.h"
#include "components/msgs/world.h"
#include "components/omni_plant/world_spec.h"
#include "framework/core/context.h"

namespace cohort {

namespace plant {
class SimbodyWorld;
}

/// The plant's mutable part: the Simbody world, built at the first step.
struct PlantRuntime {
  std::unique_ptr<plant::SimbodyWorld> world;  ///< copied deeply: each context owns its world
  std::int64_t last_obstacles_ns = 0;          ///< when the obstacles were last published [ns]
  PlantRuntime();
  PlantRuntime(const PlantRuntime& o);
  PlantRuntime& operator=(const PlantRuntime& o);
  ~PlantRuntime();
};

class OmniPlant : public Component {
 public:
  explicit OmniPlant(Builder& b);
  void step(Context& ctx) const override;

 private:
  void read_commands(Context& ctx, plant::SimbodyWorld& w) const;
  void publish(Context& ctx, const plant::SimbodyWorld& w, PlantRuntime& rt) const;

  InputPort<msgs::BodyVelocity> commands_;
  OutputPort<msgs::TeamStates> states_;
  OutputPort<msgs::BallTruth> ball_;
  OutputPort<msgs::CollisionLog> collisions_;
  OutputPort<msgs::Obstacles> obstacles_;
  OutputPort<msgs::Boxes> boxes_;
  StateHandle<PlantRuntime> runtime_;
  plant::WorldSpec spec_;
  double command_timeout_ = 0;
  bool valid_ = false;
};

}  // namespace cohort
