// The mode_switch family's entry in the component registry.
#include "components/mode_switch/link_dropout.h"
#include "components/mode_switch/mode_switch.h"
#include "framework/core/registry.h"

namespace cohort {

void register_mode_switch(Registry& r) {
  r.add<ModeSwitch>("mode_switch", "target / leader mode switch with hysteresis and leader take-over");
  r.add<TeamDropout>("team_dropout", "relays team states with one robot falling silent for a while");
  r.add<CmdDropout>("cmd_dropout", "relays velocity commands, none for a while");
}

}  // namespace cohort
