// The mode_switch family's entry in the component registry.
#include "components/mode_switch/mode_switch.h"
#include "framework/core/registry.h"

namespace cohort {

void register_mode_switch(Registry& r) {
  r.add<ModeSwitch>("mode_switch", "target / leader mode switch with hysteresis and leader take-over");
}

}  // namespace cohort
