// Shared by the commands that read a graph: --set/--duration/--seed and error printing.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "framework/core/graph_spec.h"
#include "framework/core/registry.h"
#include "framework/graph/loader.h"
#include "framework/record/mcap_reader.h"

namespace cohort {

/// Loads a graph; on errors prints them all to stderr (file:line:column: error: ...) and returns nullopt.
std::optional<GraphSpec> load_or_report(const std::string& path, const Registry& reg,
                                        const LoadOptions& opts);

/// The channels of an open recording with their schema names, as the provider of a graph's
/// external channels (LoadOptions::external).
ExternalChannels channels_of(const record::McapReader& reader, const std::string& file);

}  // namespace cohort
