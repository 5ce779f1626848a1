// The report subcommands, one registration function each (report_commands.cpp calls them).
#pragma once

#include <CLI/CLI.hpp>

namespace cohort::report {

/// `cohort export FILE --format csv --out DIR`
void add_export_command(CLI::App& app, int& exit_code);
/// `cohort metrics FILE [--json] [--d-val M]`
void add_metrics_command(CLI::App& app, int& exit_code);
/// `cohort plot FILE --out DIR`
void add_plot_command(CLI::App& app, int& exit_code);

}  // namespace cohort::report
