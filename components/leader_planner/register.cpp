// The leader_planner family's entries in the component registry.
#include "components/leader_planner/approach.h"
#include "components/leader_planner/leader_planner.h"
#include "components/leader_planner/path_follower.h"
#include "framework/core/registry.h"

namespace cohort {

void register_leader_planner(Registry& r) {
  r.add<LeaderPlanner>("leader_planner",
                       "search planner of the leader: lawnmower with OMPL paths around obstacles");
  r.add<PathFollower>("path_follower", "reactive path follower of the searching leader");
  r.add<Approach>("approach", "Track-mode detour round what blocks the line to the target (OMPL)");
}

}  // namespace cohort
