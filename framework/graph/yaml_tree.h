// A YAML document as a small tree that remembers where each node was written. yaml-cpp nodes
// lose their marks when copied or built, and include substitution needs to build new trees.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "framework/core/graph_spec.h"
#include "framework/graph/diagnostics.h"

namespace cohort {

struct YamlNode {
  enum Kind { Null, Scalar, Seq, Map };
  Kind kind = Null;
  std::string text;             ///< scalar text
  bool plain = true;            ///< scalar was written unquoted (so it may be a number or a bool)
  bool poisoned = false;        ///< an error was already reported for it (skip follow-on errors)
  std::vector<YamlNode> items;  ///< Seq
  std::vector<std::pair<YamlNode, YamlNode>> entries;  ///< Map: key node, value node
  SourceLoc loc;

  bool is_map() const { return kind == Map; }
  bool is_seq() const { return kind == Seq; }
  bool is_scalar() const { return kind == Scalar; }
  /// Value of a map key, or nullptr.
  const YamlNode* get(const std::string& key) const;
  /// "a mapping", "a list", "a scalar", "nothing"
  const char* kind_name() const;
};

/// A graph file's size at most [bytes]: hostile input stays bounded before it is parsed.
inline constexpr std::size_t kMaxGraphFileBytes = 1u << 20;
/// Nodes of one YAML document at most, aliases expanded (an alias of an alias of ... would
/// otherwise grow the tree exponentially).
inline constexpr std::size_t kMaxYamlNodes = 100000;

/// Parses YAML text; on a syntax error reports it at its place and returns false. Duplicate
/// keys in a mapping are errors too (yaml-cpp would keep one silently). Text over
/// kMaxGraphFileBytes and documents over kMaxYamlNodes are errors.
bool parse_yaml(const std::string& text, const std::string& file, YamlNode& out, Diagnostics& diag);

/// Reads a file and parses it; a missing file is reported at `from`.
bool parse_yaml_file(const std::string& path, const SourceLoc& from, YamlNode& out, std::string* text,
                     Diagnostics& diag);

}  // namespace cohort
