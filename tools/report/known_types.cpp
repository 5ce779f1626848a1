#include "tools/report/known_types.h"

#include <vector>

#include "components/msgs/boxes.h"
#include "components/msgs/geometry.h"
#include "components/msgs/merged.h"
#include "components/msgs/mode.h"
#include "components/msgs/nmpfc.h"
#include "components/msgs/path.h"
#include "components/msgs/robot.h"
#include "components/msgs/scalar.h"
#include "components/msgs/target.h"
#include "components/msgs/world.h"

namespace cohort::report {

namespace {
template <class... T>
std::vector<const MsgType*> types_of() {
  return {msg_type<T>()...};
}
}  // namespace

const MsgType* find_msg_type(const std::string& schema_name) {
  using namespace cohort::msgs;
  static const std::vector<const MsgType*> known =
      types_of<Vec2, Pose2, Twist2, Cov2, RobotState, TeamStates, BodyVelocity, TeamCommands, BallTruth,
               Observation, TargetEstimate, MergedCovariance, Mode, ModeSwitch, Disc, Obstacles, Collision,
               CollisionLog, Box, Boxes, NmpfcTerms, NmpfcPlan, Path, Waypoint, SearchArea, Scalar>();
  for (const MsgType* t : known)
    if (t->name == schema_name) return t;
  return nullptr;
}

}  // namespace cohort::report
