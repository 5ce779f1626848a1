#include "components/vision/observation_model.h"

#include <algorithm>
#include <cmath>

namespace cohort::vision {

PolarVariances polar_variances(double d, double ka, double kb) {
  const double dd = std::max(d, 1e-6);
  return {ka * dd * dd, kb / dd};
}

Cov world_covariance(double d, double bearing, double k1, double k2, double d_min) {
  const double dd = std::max(d, d_min);
  const double along = k1 * dd * dd;
  const double across = k2 * dd;
  const double c = std::cos(bearing), s = std::sin(bearing);
  // R diag(along, across) R^T with R the rotation by the bearing.
  return {c * c * along + s * s * across, c * s * (along - across), s * s * along + c * c * across};
}

}  // namespace cohort::vision
