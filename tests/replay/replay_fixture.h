// Shared by the replay and rerun tests: a recording of a graph made the way `cohort run --record`
// makes one (every topic, run metadata), and running the `cohort` binary.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "tests/support/cli_run.h"

namespace cohort::replay_testing {

/// Runs `graph` (a path under the source tree, or absolute) in simulated time with the given
/// --set lines and records the topics matching `topics` (globs; empty: all) to `out`. Returns the number of
/// messages per topic.
std::map<std::string, std::uint64_t> record_graph(const std::string& graph, const std::string& out,
                                                  const std::vector<std::string>& sets = {},
                                                  double duration_s = 0, const std::string& topics = "");

using CliResult = cohort::testing::CliResult;

/// Runs COHORT_BINARY_DIR/cohort with `args` (shell words) from the source directory.
CliResult run_cohort(const std::string& args);

/// A fresh path in the test's temporary directory.
std::string scratch(const std::string& name);

}  // namespace cohort::replay_testing
