// Recording analysis commands of `cohort`: export, metrics, plot (issue 6).
#include "framework/cli/commands.h"

namespace cohort {

void add_report_commands(CLI::App& app, int& exit_code) {
  (void)app;
  (void)exit_code;
}

}  // namespace cohort
