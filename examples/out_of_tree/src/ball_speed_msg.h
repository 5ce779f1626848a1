// The message of the ball_speed component: this library's own type, next to cohort's.
#pragma once

#include "framework/core/msg.h"

namespace ball_monitor {

/// The ball's speed, as measured and low-pass filtered.
struct BallSpeed {
  double raw = 0;           ///< speed of the latest ball sample [m/s]
  double filtered = 0;      ///< first-order low-pass of raw [m/s]
  bool over_limit = false;  ///< filtered is above the component's limit
  COHORT_MESSAGE("ball_monitor::BallSpeed", raw, filtered, over_limit)
};

}  // namespace ball_monitor
