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

#include <cstdint>
#include <optional>

#include "components/msgs/boxes.h"
#include "components/msgs/mode.h"
#include "components/msgs/nmpfc.h"
#include "components/msgs/path.h"
#include "components/msgs/robot.h"
#include "components/msgs/target.h"
#include "components/msgs/world.h"
#include "components/nmpfc/controller.h"
#include "components/nmpfc/still_target.h"
#include "framework/core/component.h"
#include "framework/core/context.h"

namespace cohort::nmpfc {

/// What the component remembers between steps.
struct Memory {
  Controls u = Controls::Zero();  ///< the last solution (the next warm start, shifted)
  bool has_solution = false;      ///< u is valid
  bool sent_last = false;         ///< a cmd was published at the previous step
  BodyCmd last;                   ///< that cmd
  StillTarget still;              ///< the target at rest (still_target.h)
  int side = 0;                   ///< the committed way round a moving leader (side.h)
};

/// Why a step brakes instead of solving.
struct StopReason {
  std::uint32_t bit = 0;  ///< the plan's warning bit (msgs::NmpfcWarning)
  const char* what = "";  ///< the warning counted (a string literal)
};

/// One step's inputs read into the problem to solve.
struct StepInput {
  Problem problem;
  BodyCmd previous;            ///< U(k-1): the last cmd sent, else the robot's velocity; braking starts here
  bool follow = false;         ///< Follow mode: problem.center is the leader
  std::int32_t leader_id = 0;  ///< the leader followed (Follow mode)
  bool detouring = false;      ///< Track mode, heading for the detour's waypoint
  std::uint32_t warnings = 0;  ///< msgs::NmpfcWarning bits of conditions that do not stop the solve
};

class NmpfcComponent : public Component {
 public:
  explicit NmpfcComponent(Builder& b);
  void step(Context& ctx) const override;

 private:
  // A step: read the inputs into a problem (or a reason to stop), solve, publish cmd and plan.

  /// Reads own state, the target or leader, the detour, the mates and the obstacles into `in`
  /// (in.previous holds the last cmd, or rest); returns why it cannot solve instead.
  /// sent_before: a cmd was published at the previous step.
  std::optional<StopReason> read(Context& ctx, const msgs::Mode* mode, bool sent_before, StepInput& in) const;
  /// The leader (Follow) or the target, or an active detour's waypoint (Track), as the centre.
  std::optional<StopReason> read_center(Context& ctx, const msgs::TeamStates& team, StepInput& in) const;
  /// Every robot of the team but this one.
  std::optional<StopReason> read_mates(const msgs::TeamStates& team, Problem& p) const;
  /// The usable discs and boxes of the inputs, and the walls.
  void read_obstacles(Context& ctx, StepInput& in) const;
  /// The configuration of this solve: D_M and the close zone for the team's size (team.h), p_val
  /// by mode; D_val = 0 and no rest term on a detour.
  Config config_for(const StepInput& in) const;
  /// In Track mode (not on a detour) the target the solve sees: held at rest (still_target.h).
  void hold_target(Memory& mem, StepInput& in) const;
  /// Publishes cmd and the Solved plan, and keeps the solution for the next warm start.
  void publish(Context& ctx, Memory& mem, const StepInput& in, const Config& c, const Solution& sol) const;
  /// Publishes the leader's plan and no cmd.
  void lead(Context& ctx, Memory& mem) const;
  /// Brakes (within the limits), counts why.what, publishes cmd and a Stopped plan.
  void stop(Context& ctx, Memory& mem, const BodyCmd& previous, const StopReason& why) const;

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
  bool use_detour_ = true;     ///< follow an active detour in Track mode
  bool scale_to_team_ = true;  ///< D_M and the close zone from the team's ring spacing (team.h)
  StillHold still_;            ///< the hold of a target at rest; release 0 = off
  Config config_;
  int n_walls_ = 0;  ///< 4 when the `walls` parameter names a field, else 0
  std::array<Wall, 4> walls_;
};

}  // namespace cohort::nmpfc
