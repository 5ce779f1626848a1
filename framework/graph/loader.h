// Graph files: load, resolve includes and overrides, and validate against the registry, all
// before anything runs. See README.md ("Graph files") for the format and
// framework/graph/graph.schema.json for its JSON Schema.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "framework/core/graph_spec.h"
#include "framework/core/registry.h"
#include "framework/graph/diagnostics.h"

namespace cohort {

struct LoadOptions {
  std::vector<std::string> overrides;  ///< "component.param=value" or "clock.key=value"
  std::optional<double> duration_s;    ///< replaces clock.duration
  std::optional<std::uint64_t> seed;   ///< replaces clock.seed
};

/// Loads and validates a graph file. On any error returns nullopt with every error found in
/// `diag` (several errors in one file are all reported).
std::optional<GraphSpec> load_graph(const std::string& path, const Registry& registry,
                                    const LoadOptions& options, Diagnostics& diag);

/// The same, from text (for tests and tools); `file` names it in messages and anchors includes.
std::optional<GraphSpec> load_graph_text(const std::string& text, const std::string& file,
                                         const Registry& registry, const LoadOptions& options,
                                         Diagnostics& diag);

}  // namespace cohort
