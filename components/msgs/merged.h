// The team's merged target covariance as one estimator saw it (the paper's Sigma_Merged).
#pragma once

#include <cstdint>

#include "components/msgs/geometry.h"
#include "framework/core/msg.h"

namespace cohort::msgs {

/// Sigma_Merged = (sum of the accepted observations' inverse covariances)^-1 at one step.
struct MergedCovariance {
  std::int32_t robot_id = 0;   ///< robot whose estimator merged them
  std::int32_t observers = 0;  ///< observations merged (0: none this step, covariance zero)
  Cov2 covariance;             ///< [m^2]
  double det = 0;              ///< det Sigma_Merged [m^4]
  double stamp = 0;            ///< [s]
  COHORT_MESSAGE("cohort::msgs::MergedCovariance", robot_id, observers, covariance, det, stamp)
};

}  // namespace cohort::msgs
