// vision: one robot's omnidirectional camera as a component (see camera.h for the model).
#pragma once

#include <vector>

#include "components/msgs/boxes.h"
#include "components/msgs/robot.h"
#include "components/msgs/target.h"
#include "components/msgs/world.h"
#include "components/vision/camera.h"
#include "framework/core/context.h"

namespace cohort {

/// The camera's random stream, seeded from the instance seed at the first step.
struct VisionState {
  vision::Rng rng;
  bool seeded = false;
  std::vector<vision::Blocker> blockers;  ///< scratch: what may hide the target this frame
};

class Vision : public Component {
 public:
  explicit Vision(Builder& b);
  void step(Context& ctx) const override;

 private:
  InputPort<msgs::TeamStates> states_;
  InputPort<msgs::BallTruth> ball_;
  InputPort<msgs::Obstacles> obstacles_;
  InputPort<msgs::Boxes> boxes_;
  OutputPort<msgs::Observation> observation_;
  StateHandle<VisionState> state_;
  int id_ = 1;
  double robot_radius_ = 0.25;
  vision::CameraSettings cam_;
};

}  // namespace cohort
