#include "components/vision/vision.h"

#include <vector>

#include "components/msgs/world_reading.h"

namespace cohort {

Vision::Vision(Builder& b)
    : states_(
          b.input<msgs::TeamStates>("states", "poses of the whole team (the robot's own and its mates')")),
      ball_(b.input<msgs::BallTruth>("ball", "where the target really is")),
      obstacles_(b.input<msgs::Obstacles>("obstacles", "static discs that hide the target", Need::Optional)),
      boxes_(b.input<msgs::Boxes>("boxes", "static boxes that hide the target", Need::Optional)),
      observation_(b.output<msgs::Observation>("observation",
                                               "this frame's observation [d, phi], its world "
                                               "position and eq. 17 covariance")),
      state_(b.state<VisionState>("rng", VisionState{},
                                  "random stream of the noise, seeded from the instance seed")) {
  b.doc(
      "Omnidirectional camera of one robot: observation [d, phi] with eq. 16 noise, world position and eq. "
      "17 "
      "covariance, maximum range, occlusion by teammates and obstacles (libccd), dropouts, false "
      "detections.");
  b.rate(25);
  b.feedthrough(true);
  id_ = static_cast<int>(b.integer("id").range(1, 1000).doc("robot this camera is on").required());
  cam_.k1 =
      b.real("k1").range(0.0, 10.0).doc("K1 of eq. 17 (= Ka of eq. 16): distance variance K1 d^2").def(0.01);
  cam_.k2 = b.real("k2")
                .unit("m")
                .range(0.0, 10.0)
                .doc("K2 of eq. 17 (= Kb + Ka Kb): across-sight variance K2 d")
                .def(0.0012);
  cam_.noise =
      b.flag("noise").doc("draw [d, phi] from eq. 16 (off: exact, as the paper's simulations)").def(false);
  cam_.max_range =
      b.real("max_range").unit("m").range(0.1, 1000.0).doc("targets farther away are not seen").def(10.0);
  cam_.occlusion = b.flag("occlusion").doc("teammates and obstacles hide the target").def(true);
  robot_radius_ =
      b.real("robot_radius").unit("m").range(0.0, 2.0).doc("teammates' disc radius, for occlusion").def(0.25);
  cam_.dropout = b.real("dropout")
                     .range(0.0, 1.0)
                     .doc("probability that a visible target is missed in a frame")
                     .def(0.0);
  cam_.false_rate =
      b.real("false_rate").range(0.0, 1.0).doc("probability of a false detection in a frame").def(0.0);
  cam_.pose_sigma = b.real("pose_sigma")
                        .unit("m")
                        .range(0.0, 10.0)
                        .doc("own-position localisation error (with noise)")
                        .def(0.0);
  cam_.heading_sigma = b.real("heading_sigma")
                           .unit("rad")
                           .range(0.0, 3.2)
                           .doc("own-heading localisation error (with noise)")
                           .def(0.0);
}

void Vision::step(Context& ctx) const {
  VisionState& st = ctx.state(state_);
  if (!st.seeded) {
    st.rng.reseed(ctx.seed());
    st.seeded = true;
  }
  msgs::Observation& out = ctx.write(observation_);
  out = msgs::Observation{};
  out.robot_id = id_;
  out.stamp = ctx.time();
  const msgs::TeamStates* team = ctx.get(states_);
  const msgs::RobotState* me = team ? team->find(id_) : nullptr;
  if (!me) {
    ctx.warn("vision: no state for this robot yet");
    return;
  }
  const msgs::BallTruth* ball = ctx.get(ball_);
  std::vector<vision::Blocker>& blockers = st.blockers;
  blockers.clear();
  if (cam_.occlusion) {
    for (const auto& r : team->robots)
      if (r.id != id_) blockers.push_back(vision::Blocker::disc(r.pose.x, r.pose.y, robot_radius_));
    const msgs::UsableObstacles world =
        msgs::usable_obstacles(ctx.get(obstacles_), ctx.get(boxes_), ctx,
                               "vision: an obstacle with a non-finite value or a negative size was ignored");
    for (const auto& d : world.discs)
      blockers.push_back(vision::Blocker::disc(d.center.x, d.center.y, d.radius));
    for (const auto& k : world.boxes)
      blockers.push_back(vision::Blocker::rect(k.center.x, k.center.y, k.size_x, k.size_y, k.theta));
  }
  const vision::Pose self{me->pose.x, me->pose.y, me->pose.theta};
  const bool present = ball && ball->present;
  const vision::Detection det = vision::observe(cam_, self, present, present ? ball->position.x : 0,
                                                present ? ball->position.y : 0, blockers, st.rng);
  out.visible = det.visible;
  if (!det.visible) return;
  out.d = det.d;
  out.phi = det.phi;
  out.position = {det.wx, det.wy};
  out.covariance = {det.cov.xx, det.cov.xy, det.cov.yy};
}

}  // namespace cohort
