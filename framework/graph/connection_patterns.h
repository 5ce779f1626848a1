// Connections whose `from` is a pattern (`vision_*.observation`): one connection per matching
// output, in the order of the graph's components, less the channels listed in `except`.
#pragma once

#include <string>
#include <vector>

#include "framework/core/registry.h"
#include "framework/graph/raw_graph.h"

namespace cohort {

/// A component of the graph as the patterns see it: its name and its type's schema (null when
/// the type is unknown; such a component matches nothing).
struct NamedSchema {
  std::string name;
  const ComponentSchema* schema = nullptr;
};

/// True when `name` matches `glob`, in which '*' stands for any run of characters (none too).
bool glob_match(const std::string& glob, const std::string& name);

/// The connections with every pattern `from` replaced, in place, by its matches. Reports (and
/// drops) a pattern that matches nothing, a '*' outside a `from`'s component name, an `except`
/// entry that is not among its pattern's matches and an `except` without a pattern.
std::vector<RawConnection> expand_patterns(const std::vector<RawConnection>& connections,
                                           const std::vector<NamedSchema>& components, Diagnostics& diag);

}  // namespace cohort
