// The NMPFC cost: (18a-g) with a target, (19a-f) following a leader, plus cohort's rest and
// spread terms, each term reported separately, and its exact gradient by a reverse (adjoint)
// pass over the predicted trajectory. Controls are the Nc body-frame moves U(k..k+Nc-1); the
// last is held.
#pragma once

#include <array>

#include <Eigen/Core>

#include "components/nmpfc/models.h"
#include "components/nmpfc/scene.h"
#include "components/nmpfc/settings.h"

namespace cohort::nmpfc {

/// Nc body-frame moves stacked as [v0, vn0, w0, v1, vn1, w1, ...]; entries past 3 Nc are unused.
using Controls = Eigen::Matrix<double, 3 * kMaxControls, 1>;

/// Move c of u.
inline BodyCmd move(const Controls& u, int c) {
  return BodyCmd{u[3 * c], u[3 * c + 1], u[3 * c + 2]};
}
inline void set_move(Controls& u, int c, const BodyCmd& m) {
  u[3 * c] = m.v;
  u[3 * c + 1] = m.vn;
  u[3 * c + 2] = m.w;
}

/// The value of each term summed over the horizon, named by its equation in cost (18).
/// In Follow mode (19a-f) map to distance, facing, position, mates, obstacles, effort.
struct Terms {
  double covariance = 0;  ///< (18a)
  double distance = 0;    ///< (18b) / (19a)
  double facing = 0;      ///< (18c) / (19b)
  double position = 0;    ///< (18d) / (19c)
  double mates = 0;       ///< (18e) / (19d)
  double obstacles = 0;   ///< (18f) / (19e)
  double effort = 0;      ///< (18g) / (19f)
  double rest = 0;        ///< cohort's rest term
  double spread = 0;      ///< cohort's spread term (Weights::spread)
  double total = 0;
};

/// The predicted poses k..k+Np (index 0 is the start).
using Trajectory = std::array<Pose, kMaxHorizon + 1>;

/// The cost of controls u; fills terms and the predicted trajectory when given.
double cost(const CostSettings& c, const Scene& s, const Controls& u, Terms* terms = nullptr,
            Trajectory* trajectory = nullptr);

/// The cost and its exact gradient with respect to u (entries past 3 Nc are set to zero).
double cost_and_gradient(const CostSettings& c, const Scene& s, const Controls& u, Controls& gradient,
                         Terms* terms = nullptr);

}  // namespace cohort::nmpfc
