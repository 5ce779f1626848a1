// Registers the nmpfc family with the component registry.
#include "components/nmpfc/nmpfc_component.h"
#include "framework/core/registry.h"

namespace cohort {
void register_nmpfc(Registry& r) {
  r.add<nmpfc::NmpfcComponent>("nmpfc", "Nonlinear model predictive formation controller (costs 18 and 19)");
}
}  // namespace cohort
