// Registers every component family built into this binary.
#pragma once

#include "framework/core/registry.h"

namespace cohort {
void register_all_components(Registry& r);

/// A registry of every built-in component family, registered once: what the tools, tests,
/// benchmarks and fuzz entries build and decode with (the `cohort` binary keeps its own, to which
/// component libraries add their types).
const Registry& built_in_components();
}  // namespace cohort
