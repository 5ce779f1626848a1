#include "components/nmpfc/still_target.h"

#include <algorithm>

namespace cohort::nmpfc {

TargetState hold_still(StillTarget& h, const TargetState& estimate, const StillHold& s) {
  const double speed = estimate.velocity.norm();
  if (h.holding && speed < s.moving_speed && (estimate.position - h.position).norm() <= s.release) {
    h.samples = std::min(h.samples + 1, std::max(s.window, 1));
    h.position += (estimate.position - h.position) / h.samples;
    return TargetState{h.position, Vec2::Zero()};
  }
  h.holding = speed < s.start_speed;
  h.position = estimate.position;
  h.samples = 1;
  return estimate;
}

}  // namespace cohort::nmpfc
