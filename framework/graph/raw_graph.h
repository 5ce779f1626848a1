// A graph after includes and substitution, before it is checked against the registry.
#pragma once

#include <cstddef>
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
  SourceLoc repeat_item;  ///< the `for_each` item whose include made it (line 0: none)
};

struct RawConnection {
  YamlNode from, to;
  YamlNode qos;     ///< Null when absent
  YamlNode except;  ///< channels a pattern `from` leaves out; Null when absent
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

/// Files open at once along a chain of includes at most (the top-level file counts).
inline constexpr std::size_t kMaxIncludeDepth = 16;
/// Files read for one graph at most, every include and every repeat of a `for_each` counted:
/// includes that each include a file twice would otherwise read 2^depth files.
inline constexpr std::size_t kMaxIncludeReads = 1000;

/// Reads the top-level file and everything it includes. Returns false if anything could not be
/// read or resolved (errors in diag); what could be read is still in `out`. Includes beyond
/// kMaxIncludeDepth or kMaxIncludeReads are errors.
bool read_raw_graph(const std::string& path, const std::string* text, RawGraph& out, Diagnostics& diag);

/// Checks a raw graph against the registry and produces the runnable spec.
bool validate_graph(const RawGraph& raw, const Registry& registry, const std::vector<std::string>& overrides,
                    const ExternalChannels* provider, GraphSpec& out, Diagnostics& diag);

}  // namespace cohort
