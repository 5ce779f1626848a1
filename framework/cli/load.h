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

/// The graph of the recording's "cohort.run" metadata (graph text, path for includes, seed,
/// overrides), with `sets` applied after the recorded overrides. When it has none or the graph
/// does not load, prints why to stderr as "COMMAND: error: ..." (nothing when `command` is null)
/// and returns nullopt.
std::optional<GraphSpec> recorded_graph(const record::McapReader& reader, const std::string& file,
                                        const Registry& reg, const std::vector<std::string>& sets,
                                        const char* command);

}  // namespace cohort
