// A graph after includes and substitution, before it is checked against the registry.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "framework/core/registry.h"
#include "framework/graph/loader.h"
#include "framework/graph/yaml_tree.h"

namespace cohort {

struct RawComponent {
  YamlNode name, type, rate, process;                 ///< rate/process: Null when absent
  std::vector<std::pair<YamlNode, YamlNode>> params;  ///< key node, value node
  SourceLoc loc;
};

struct RawConnection {
  YamlNode from, to;
  YamlNode qos;  ///< Null when absent
  SourceLoc loc;
};

struct RawGraph {
  std::string file;
  std::vector<std::string> files;
  std::string source_text;
  YamlNode clock;          ///< Null when absent
  YamlNode external;       ///< the top-level `external:` list; Null when absent
  SourceLoc external_key;  ///< where its key is
  YamlNode plugins;        ///< the top-level `plugins:` list of component libraries; Null when absent
  std::vector<RawComponent> components;
  std::vector<RawConnection> connections;
};

/// Reads the top-level file and everything it includes. Returns false if anything could not be
/// read or resolved (errors in diag); what could be read is still in `out`.
bool read_raw_graph(const std::string& path, const std::string* text, RawGraph& out, Diagnostics& diag);

/// Checks a raw graph against the registry and produces the runnable spec.
bool validate_graph(const RawGraph& raw, const Registry& registry, const std::vector<std::string>& overrides,
                    const ExternalChannels* provider, GraphSpec& out, Diagnostics& diag);

}  // namespace cohort
