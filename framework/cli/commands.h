// The `cohort` command line: one function per command, registered on a CLI11 app.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <string>

#include "framework/core/registry.h"

namespace cohort {

/// Exit codes of `cohort`, documented in the README.
enum Exit : int {
  kOk = 0,        ///< success
  kFailure = 1,   ///< the run failed (a component threw, a file could not be written, a rerun diverged)
  kBadInput = 2,  ///< bad command line, graph or file
};

/// Defined by the components library the binary links (generated into the build tree from
/// components/all_components.cpp.in, for the families that were built); the
/// framework names it without including components/, so the include direction holds.
void register_all_components(Registry& r);

/// Defined by tools/report (recording analysis that needs the robotics messages and metrics):
/// adds its subcommands (export, metrics, plot). Named here, defined there, so that no framework
/// file includes components/.
void add_report_commands(CLI::App& app, const Registry& registry, int& exit_code);

/// Each add_* registers a subcommand whose callback stores its exit code in `exit_code`.
void add_run_command(CLI::App& app, const Registry& reg, int& exit_code);
void add_check_command(CLI::App& app, const Registry& reg, int& exit_code);
void add_components_command(CLI::App& app, const Registry& reg, int& exit_code);
void add_graph_command(CLI::App& app, const Registry& reg, int& exit_code);
void add_info_command(CLI::App& app, int& exit_code);
void add_replay_command(CLI::App& app, const Registry& reg, int& exit_code);
void add_rerun_command(CLI::App& app, const Registry& reg, int& exit_code);
void add_idl_command(CLI::App& app, const Registry& reg, int& exit_code);
void add_launch_command(CLI::App& app, const Registry& reg, int& exit_code);
void add_record_command(CLI::App& app, const Registry& reg, int& exit_code);
void add_merge_command(CLI::App& app, int& exit_code);

}  // namespace cohort
