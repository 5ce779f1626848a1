// The inputs of one solve (Problem) and what the cost needs of them, predicted over the horizon
// once per solve (Scene): the target or leader, the mates at constant velocity, the static
// obstacles, and the mates' merged information for (18a). Fixed capacity: no heap.
#pragma once

#include <algorithm>
#include <array>

#include "components/geometry/obstacles.h"
#include "components/nmpfc/boundary.h"
#include "components/nmpfc/geometry.h"
#include "components/nmpfc/models.h"
#include "components/nmpfc/settings.h"

namespace cohort::nmpfc {

/// Most mates one solve considers.
inline constexpr int kMaxMates = 63;
/// Most obstacles one solve considers.
inline constexpr int kMaxObstacles = 32;

/// A teammate as the robot knows it.
struct Mate {
  Vec2 position = Vec2::Zero();  ///< [m]
  Vec2 velocity = Vec2::Zero();  ///< world frame [m/s]
};

/// A static disc obstacle: the shared shape.
using DiscObstacle = geom::Disc;

/// det of the merged covariance of n robots spread evenly at distance d (n >= 2: the lines of
/// sight balanced, sum u u^T = n/2 I; n = 1: a lone robot) [m^4].
double ideal_merged_determinant(int n, double d, double k1, double k2);

/// The distance below which (18a) holds eq. 17 constant [m]: D_val for Uncertainty::Outside.
inline double uncertainty_min_distance(const CostSettings& c) {
  return c.uncertainty == Uncertainty::Outside ? std::max(c.cov_min_distance, c.d_val) : c.cov_min_distance;
}

/// What one robot knows at the start of a solve.
struct Problem {
  CostMode mode = CostMode::Track;
  Pose pose;         ///< own pose at k
  BodyCmd previous;  ///< U(k-1), the command in force until now
  double dt = 0.1;   ///< time since U(k-1) was set: the first move's acceleration limit [s]
  /// Track: the target (eq. 5). Follow: the leader's position and velocity.
  TargetState center;
  int n_mates = 0;  ///< mates (in Follow the leader is one of them)
  std::array<Mate, kMaxMates> mates;
  int n_obstacles = 0;
  std::array<DiscObstacle, kMaxObstacles> obstacles;
  int n_boxes = 0;  ///< static boxes (boundary.h)
  std::array<BoxObstacle, kMaxObstacles> boxes;
  int n_walls = 0;  ///< walls around the field (boundary.h)
  std::array<Wall, 4> walls;
  /// Follow mode: the committed way round the leader (side.h), +1 counterclockwise, -1 clockwise,
  /// 0 none.
  int side = 0;
};

/// The Problem predicted over the horizon; index i is step k+i (index 0 is now).
struct Scene {
  CostMode mode = CostMode::Track;
  Pose start;
  double cos0 = 1, sin0 = 0;  ///< of start.theta
  BodyCmd previous;
  std::array<Vec2, kMaxHorizon + 1> center;      ///< target (leader) position [m]
  std::array<Vec2, kMaxHorizon + 1> center_vel;  ///< its velocity [m/s]
  std::array<Vec2, kMaxHorizon + 1> rest_vel;    ///< moving * center_vel: the rest term's reference [m/s]
  std::array<Vec2, kMaxHorizon + 1> center_dir;  ///< eq. 8, zero at rest
  std::array<double, kMaxHorizon + 1> moving;    ///< weight of (18d)/(19c) in [0, 1] (still_speed ramp)
  bool covariance = false;                       ///< (18a) is evaluated
  /// 1 / det of the merged covariance of the whole team spread evenly at D_val: (18a) is
  /// lambda_a det(Sigma_merged) / det(Sigma_ideal), so lambda_a is what the ideal formation
  /// costs per step, whatever K1 K2 and the team size [1/m^4].
  double cov_scale = 1;
  std::array<Mat2, kMaxHorizon + 1> mates_info;                   ///< the mates' merged information [1/m^2]
  bool spread = false;                                            ///< the spread term is evaluated
  double spread_scale = 1;                                        ///< 1 / team size^2
  std::array<Vec2, kMaxHorizon + 1> mates_bearings;               ///< sum of the mates' unit bearings
  Vec2 radial = Vec2(1, 0);                                       ///< line of sight at k, world frame
  Vec2 tangential = Vec2(0, 1);                                   ///< rot90(radial)
  double center_distance = 0;                                     ///< distance to the centre at k [m]
  int n_mates = 0;                                                ///< mates kept after culling
  std::array<std::array<Vec2, kMaxMates>, kMaxHorizon + 1> mate;  ///< [step][mate] position [m]
  int n_obstacles = 0;                                            ///< obstacles kept after culling
  std::array<DiscObstacle, kMaxObstacles> obstacle;
  int n_boxes = 0;  ///< boxes kept after culling
  std::array<BoxObstacle, kMaxObstacles> box;
  int n_walls = 0;  ///< walls kept after culling
  std::array<Wall, 4> wall;
  int side = 0;  ///< Problem::side in Follow mode, else 0
};

/// Predicts the problem over the horizon. Mates and obstacles (discs, boxes, walls) that cannot come within
/// D_M (D_O) of the robot at its speed limit are dropped when c.cull is set; their one-sided terms are zero
/// anyway, so this changes no cost. Requires validate(c) == "" and finite inputs.
void prepare(const Config& c, const Problem& p, Scene& s);

}  // namespace cohort::nmpfc
