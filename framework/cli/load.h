// Shared by the commands that read a graph: --set/--duration/--seed and error printing.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "framework/core/graph_spec.h"
#include "framework/core/registry.h"
#include "framework/graph/loader.h"

namespace cohort {

/// Loads a graph; on errors prints them all to stderr (file:line:column: error: ...) and returns nullopt.
std::optional<GraphSpec> load_or_report(const std::string& path, const Registry& reg,
                                        const LoadOptions& opts);

}  // namespace cohort
