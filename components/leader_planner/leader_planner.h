// leader_planner: while this robot leads a search (mode Follow, leader_id == id), walks a search
// pattern over the area and publishes a collision-free path through its next points (OMPL
// RRT-Connect where the straight way is blocked; see search_planner.h and ompl_planner.h).
// Otherwise it publishes nothing, and a later lead starts a fresh search from where the robot is.
// Mates whose state stopped advancing are planned around where they may have stopped
// (silent_robots.h): connect `team` to what this robot hears of the team.
#pragma once

#include "components/leader_planner/search_planner.h"
#include "components/leader_planner/silent_robots.h"
#include "components/msgs/boxes.h"
#include "components/msgs/mode.h"
#include "components/msgs/path.h"
#include "components/msgs/robot.h"
#include "components/msgs/world.h"
#include "framework/core/context.h"

namespace cohort {

class LeaderPlanner : public Component {
 public:
  explicit LeaderPlanner(Builder& b);
  void step(Context& ctx) const override;

  /// What the planner keeps between steps.
  struct Memory {
    bool active = false;  ///< leading a search now
    planner::SearchState search;
    std::vector<planner::HeardRobot> heard;  ///< every member's newest stamp, heard always
  };

 private:
  InputPort<msgs::TeamStates> team_;
  InputPort<msgs::Mode> mode_;
  InputPort<msgs::Obstacles> obstacles_;
  InputPort<msgs::Boxes> boxes_in_;
  InputPort<msgs::SearchArea> area_in_;
  OutputPort<msgs::Path> path_;
  OutputPort<msgs::Waypoint> waypoint_;
  StateHandle<Memory> memory_;

  std::int32_t id_ = 0;
  planner::Rect area_;  ///< area from the parameters [m]
  planner::SearchConfig config_;
  double footprint_ = 0.25;                  ///< robot disc plus clearance [m]
  double robot_radius_ = 0.25;               ///< a silent mate's disc [m]
  double silent_after_ = 0.5;                ///< a mate silent this long is an obstacle [s]
  double silent_coast_ = 1.0;                ///< how long it may move on at its last velocity [s]
  std::vector<planner::BoxObstacle> boxes_;  ///< static boxes from the parameters, and the walls
};

}  // namespace cohort
