// Graph files: load, resolve includes and overrides, and validate against the registry, all
// before anything runs. See README.md ("Graph files") for the format and
// framework/graph/graph.schema.json for its JSON Schema.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "framework/core/graph_spec.h"
#include "framework/core/registry.h"
#include "framework/graph/diagnostics.h"

namespace cohort {

/// What provides a graph's external channels when it runs (a recording today): what the validator
/// checks the graph's `external:` list and the channels' types against.
struct ExternalChannels {
  std::string name;     ///< the provider in messages: "the recording run.mcap"
  std::string listing;  ///< how a user lists its channels: "`cohort info run.mcap` lists its channels"
  /// topic -> schema name (the message type's IDL name, e.g. "cohort::msgs::TeamStates")
  std::vector<std::pair<std::string, std::string>> channels;
};

struct LoadOptions {
  std::vector<std::string> overrides;  ///< "component.param=value" or "clock.key=value"
  std::optional<double> duration_s;    ///< replaces clock.duration
  std::optional<std::uint64_t> seed;   ///< replaces clock.seed
  /// What provides a graph's `external:` channels; without it such a graph is an error ("it
  /// runs only where something provides them").
  std::optional<ExternalChannels> external;
  /// Loads the component library a graph's `plugins:` entry names, `graph_dir` being the
  /// directory of the graph file; returns "" or why it failed. Without it a graph with
  /// `plugins:` is an error (only the `cohort` binary loads libraries).
  std::function<std::string(const std::string& name, const std::string& graph_dir)> load_plugin;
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
