// Recording analysis commands of `cohort`: export, metrics, plot. Built without them
// when the robotics components are not (COHORT_MINIMAL): they need the messages and metrics.
#include "framework/cli/commands.h"

#ifdef COHORT_REPORT_TOOLS
#include "tools/report/report_cli.h"
#endif

namespace cohort {

void add_report_commands(CLI::App& app, const Registry& registry, int& exit_code) {
#ifdef COHORT_REPORT_TOOLS
  report::add_export_command(app, registry, exit_code);
  report::add_metrics_command(app, exit_code);
  report::add_plot_command(app, exit_code);
#else
  (void)app;
  (void)registry;
  (void)exit_code;
#endif
}

}  // namespace cohort
