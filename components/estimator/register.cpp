#include "components/estimator/estimator.h"
#include "framework/core/registry.h"

namespace cohort {

void register_estimator(Registry& r) {
  r.add<Estimator>("estimator",
                   "Cooperative target estimator: constant-velocity Kalman filter, best_ball or fused");
}

}  // namespace cohort
