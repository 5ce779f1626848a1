// approach: one robot's detour to the target in Track mode (approach_planner.h). While the
// straight line from the robot to the target's neighbourhood is blocked by discs, boxes or the
// field's walls (the robot's swept footprint against them), it publishes the next waypoint of a
// collision-free path round (OMPL RRT-Connect, seeded from the graph seed); when the line is
// clear, a Detour with active = false. The NMPFC takes it as an optional input and drives toward
// the waypoint while a detour is active (components/nmpfc/README.md, decision 12). In Follow mode
// it plans nothing and publishes an inactive Detour.
#pragma once

#include <optional>
#include <vector>

#include "components/leader_planner/approach_planner.h"
#include "components/msgs/boxes.h"
#include "components/msgs/mode.h"
#include "components/msgs/path.h"
#include "components/msgs/robot.h"
#include "components/msgs/target.h"
#include "components/msgs/world.h"
#include "framework/core/context.h"

namespace cohort {

/// Track mode's detour: the next waypoint of a collision-free path to the target while the
/// straight line to it is blocked (components/nmpfc README, decision 12).
class Approach : public Component {
 public:
  explicit Approach(Builder& b);
  void step(Context& ctx) const override;

  /// What the component keeps between steps.
  struct Memory {
    planner::ApproachState approach;
  };

 private:
  /// The planner's sampling region: the field inside the walls, else `area`; grown to hold the
  /// robot at (x, y) [m] and the target.
  planner::Rect sampling_bounds(double x, double y, const msgs::TargetEstimate& target) const;

  InputPort<msgs::TeamStates> team_;
  InputPort<msgs::TargetEstimate> target_;
  InputPort<msgs::Mode> mode_;
  InputPort<msgs::Obstacles> obstacles_;
  InputPort<msgs::Boxes> boxes_in_;
  OutputPort<msgs::Detour> detour_;
  StateHandle<Memory> memory_;

  std::int32_t id_ = 0;
  planner::ApproachConfig config_;
  double footprint_ = 0.4;                   ///< robot disc plus clearance [m]
  planner::Rect bounds_;                     ///< `area`: the sampling region without walls [m]
  std::optional<planner::Rect> field_;       ///< inside the walls, when given: the sampling region [m]
  std::vector<planner::BoxObstacle> boxes_;  ///< the field's walls, as boxes
};

}  // namespace cohort
