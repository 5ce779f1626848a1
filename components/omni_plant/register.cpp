#include "components/omni_plant/omni_plant.h"
#include "framework/core/registry.h"

namespace cohort {

void register_omni_plant(Registry& r) {
  r.add<OmniPlant>("omni_plant",
                   "Simbody world: omni robots, ball with friction, obstacles, libccd collisions");
}

}  // namespace cohort
