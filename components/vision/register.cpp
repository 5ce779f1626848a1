#include "components/vision/vision.h"
#include "framework/core/registry.h"

namespace cohort {

void register_vision(Registry& r) {
  r.add<Vision>("vision",
                "Omnidirectional camera of one robot: eq. 16 noise, eq. 17 covariance, range, occlusion");
}

}  // namespace cohort
