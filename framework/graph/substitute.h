// `${...}` substitution of include arguments in a graph file's YAML tree.
#pragma once

#include <map>
#include <string>

#include "framework/graph/diagnostics.h"
#include "framework/graph/yaml_tree.h"

namespace cohort {

/// Include arguments (and a repeat's item) by name.
using Env = std::map<std::string, YamlNode>;

/// The names in env, comma-separated, or "(none)".
std::string names_of(const Env& env);

/// Replaces `${ref}` in every scalar of n. A ref is an argument's name, optionally followed by
/// `[i]` (item i of a list, from 0) and `.key` (a mapping's value), e.g. `${r[0]}`, `${p.id}`.
/// A scalar that is exactly `${ref}` takes the referenced node (so a list can be passed); inside
/// longer text the referenced node must be a scalar. Errors are reported at the scalar and the
/// node comes back poisoned.
YamlNode substitute(const YamlNode& n, const Env& env, Diagnostics& diag);

}  // namespace cohort
