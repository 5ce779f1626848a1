// path_follower: the searching leader's reactive controller (see path_tracker.h). It commands
// the robot ONLY while the robot leads a search (mode Follow with leader_id == id); in every
// other case it publishes nothing and the NMPFC drives. The plant takes, per robot, the newest
// command among its connections, so the two never need to know of each other.
#pragma once

#include "components/leader_planner/path_tracker.h"
#include "components/msgs/mode.h"
#include "components/msgs/path.h"
#include "components/msgs/robot.h"
#include "framework/core/context.h"

namespace cohort {

class PathFollower : public Component {
 public:
  explicit PathFollower(Builder& b);
  void step(Context& ctx) const override;

  struct Memory {
    planner::TrackerState tracker;
    double inactive_at = -1;  ///< last step not leading: paths planned before it are stale [s]
  };

 private:
  InputPort<msgs::TeamStates> team_;
  InputPort<msgs::Path> path_;
  InputPort<msgs::Mode> mode_;
  OutputPort<msgs::BodyVelocity> cmd_;
  StateHandle<Memory> memory_;
  std::int32_t id_ = 0;
  planner::TrackerConfig config_;
};

}  // namespace cohort
