// cohort replay (issue 6): not yet available.
#include "framework/cli/commands.h"

namespace cohort {

void add_replay_command(CLI::App& app, const Registry& reg, int& exit_code) {
  (void)app;
  (void)reg;
  (void)exit_code;
}

}  // namespace cohort
