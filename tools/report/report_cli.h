// The report subcommands, one registration function each (report_commands.cpp calls them).
#pragma once

#include <CLI/CLI.hpp>

#include "framework/core/registry.h"

namespace cohort::report {

/// `cohort export FILE --format csv --out DIR`: decodes the channels whose schema names a
/// message type of `registry` (built-in and loaded component libraries alike).
void add_export_command(CLI::App& app, const Registry& registry, int& exit_code);
/// `cohort metrics FILE [--json] [--d-val M]`
void add_metrics_command(CLI::App& app, int& exit_code);
/// `cohort plot FILE --out DIR`
void add_plot_command(CLI::App& app, int& exit_code);

}  // namespace cohort::report
