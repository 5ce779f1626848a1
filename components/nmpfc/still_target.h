// A still target seen through noisy vision: the estimate of a ball at rest wanders by a few
// centimetres (Real 1: 2.2 cm standard deviation, 0.08 m/s of estimated speed), and the 1-norms of
// cost (18) follow every move, so the robots never stand still. While the estimate stays near
// where it was when the target came to rest, the solve sees the running mean of the estimates
// since then, at rest; a target that moves off (a kick) is followed again at once.
#pragma once

#include "components/nmpfc/geometry.h"
#include "components/nmpfc/models.h"

namespace cohort::nmpfc {

/// What the controller remembers of a target at rest.
struct StillTarget {
  bool holding = false;          ///< the target counts as at rest
  Vec2 position = Vec2::Zero();  ///< mean of the estimates since it came to rest [m]
  int samples = 0;               ///< estimates in that mean (at most the window)
};

/// How a target at rest is held.
struct StillHold {
  double start_speed = 0.05;  ///< an estimate slower than this starts a hold [m/s]
  double moving_speed = 0.3;  ///< an estimate faster than this ends it [m/s]
  double release = 0.15;      ///< an estimate farther than this from the mean ends it [m]
  int window = 10;            ///< the mean runs over at most this many estimates (then exponential)
};

/// Updates the hold with this step's estimate; returns the target the solve should use: the mean
/// at rest while holding, else the estimate.
TargetState hold_still(StillTarget& h, const TargetState& estimate, const StillHold& s);

}  // namespace cohort::nmpfc
