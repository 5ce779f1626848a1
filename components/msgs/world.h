// Obstacles and contact events.
#pragma once

#include <cstdint>

#include "components/msgs/geometry.h"
#include "framework/core/msg.h"

namespace cohort::msgs {

inline constexpr std::size_t kMaxObstacles = 32;

/// A static disc obstacle.
struct Disc {
  Vec2 center;        ///< [m]
  double radius = 0;  ///< [m]
  COHORT_MESSAGE("cohort::msgs::Disc", center, radius)
};

/// Obstacles known to the team (the paper's O_l).
struct Obstacles {
  Bounded<Disc, kMaxObstacles> discs;
  COHORT_MESSAGE("cohort::msgs::Obstacles", discs)
};

/// A contact that began between two bodies.
struct Collision {
  std::int32_t a = 0;  ///< robot id, or 0 for the ball, negative for obstacle -(index+1)
  std::int32_t b = 0;
  double time = 0;      ///< when contact began [s]
  double distance = 0;  ///< centre distance at contact [m]
  COHORT_MESSAGE("cohort::msgs::Collision", a, b, time, distance)
};

/// Collisions so far.
struct CollisionLog {
  std::uint32_t total = 0;        ///< all contacts begun since the start
  Bounded<Collision, 16> recent;  ///< the most recent ones
  COHORT_MESSAGE("cohort::msgs::CollisionLog", total, recent)
};

}  // namespace cohort::msgs
