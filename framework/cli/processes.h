// The processes of a graph split by its components' `process:` tags, for `cohort run --process`,
// `cohort launch` and `cohort check`. Untagged components form the process "main".
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "framework/core/graph_spec.h"
#include "framework/core/registry.h"

namespace cohort {

/// The process of the untagged components.
inline constexpr const char* kMainProcess = "main";

/// `whole` with every untagged component in kMainProcess.
GraphSpec with_main_process(GraphSpec whole);

/// The graph's process names in order of first appearance (untagged components as kMainProcess).
std::vector<std::string> process_list(const GraphSpec& whole);

/// "a, b, c".
std::string joined(const std::vector<std::string>& names);

/// The part of `whole` (with_main_process applied) that process `name` runs; on an unknown
/// name prints "COMMAND: error: the graph has no process 'x'; its processes: ..." and returns
/// nullopt.
std::optional<GraphSpec> process_part(const GraphSpec& whole, const std::string& name,
                                      const Registry& registry, const char* command);

/// A hash of what a run computes: the clock (mode, step, duration, seed), every component (name,
/// type, rate, process, parameters) and connection. Processes of one split run must agree on it.
std::uint64_t run_hash(const GraphSpec& whole);

}  // namespace cohort
