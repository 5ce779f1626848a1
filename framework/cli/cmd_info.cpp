// cohort info FILE: what a recording holds.
#include "framework/cli/commands.h"

namespace cohort {

void add_info_command(CLI::App& app, int& exit_code) {
  (void)app;
  (void)exit_code;
}

}  // namespace cohort
