#include "fuzz/registry.h"

#include "components/all_components.h"

namespace cohort::fuzz {

const Registry& registry() {
  static const Registry r = [] {
    Registry x;
    register_all_components(x);
    return x;
  }();
  return r;
}

}  // namespace cohort::fuzz
