// The `nmpfc` component: one robot's NMPFC around the algorithm library (controller.h).
//
// Inputs: team (own state found by `id`), target, mode, obstacles, boxes (param `walls`: the
// field's), detour (optional, the `approach` component's: in Track mode, while a detour is active,
// the robot heads for its waypoint instead of the target; README decision 12). Outputs: cmd (body-frame
// velocity with id), plan (trajectory, cost terms, iterations, warnings). In Follow mode the
// leader (mode.leader_id == id) publishes no cmd: its path follower drives it. A bad or missing
// input (NaN/inf in a robot state or the target, own state or leader missing, no target, target
// at zero distance) gives a braking command within the limits and a counted warning, never NaN;
// an obstacle with a NaN/inf value or a negative size is left out with a counted warning, as by
// every family (components/msgs/world_reading.h).
#pragma once

#include "components/msgs/boxes.h"
#include "components/msgs/mode.h"
#include "components/msgs/nmpfc.h"
#include "components/msgs/path.h"
#include "components/msgs/robot.h"
#include "components/msgs/target.h"
#include "components/msgs/world.h"
#include "components/msgs/world_reading.h"
#include "components/nmpfc/controller.h"
#include "framework/core/component.h"
#include "framework/core/context.h"

namespace cohort::nmpfc {

/// What the component remembers between steps.
struct Memory {
  Controls u = Controls::Zero();  ///< the last solution (the next warm start, shifted)
  bool has_solution = false;      ///< u is valid
  bool sent_last = false;         ///< a cmd was published at the previous step
  BodyCmd last;                   ///< that cmd
};

class NmpfcComponent : public Component {
 public:
  explicit NmpfcComponent(Builder& b);
  void step(Context& ctx) const override;

 private:
  /// Brakes (within the limits), counts `what`, publishes cmd and a Stopped plan.
  void stop(Context& ctx, Memory& mem, const BodyCmd& previous, std::uint32_t bits, const char* what) const;

  InputPort<msgs::TeamStates> team_;
  InputPort<msgs::TargetEstimate> target_;
  InputPort<msgs::Mode> mode_;
  InputPort<msgs::Obstacles> obstacles_;
  InputPort<msgs::Boxes> boxes_;
  InputPort<msgs::Detour> detour_;
  OutputPort<msgs::BodyVelocity> cmd_;
  OutputPort<msgs::NmpfcPlan> plan_;
  StateHandle<Memory> memory_;
  std::int32_t id_ = 0;
  double p_val_ = 0, p_val_follow_ = 1;
  bool use_detour_ = true;  ///< follow an active detour in Track mode
  Config config_;
  int n_walls_ = 0;  ///< 4 when the `walls` parameter names a field, else 0
  std::array<Wall, 4> walls_;
};

}  // namespace cohort::nmpfc
