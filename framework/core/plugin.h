// The entry point of a component library: a shared library, built outside this repository with
// cohort_add_component_library (the installed CMake package), that the `cohort` binary loads at
// run time (README, "Writing a component in your own repository").
#pragma once

#include "framework/core/registry.h"

extern "C" {
/// Registers the library's component types; the library defines it once. `cohort` calls it with
/// an empty registry and then adds what it registered to its own.
void cohort_plugin_register(cohort::Registry& registry);
/// The cohort version and ABI the library was compiled against; defined by the source that
/// cohort_add_component_library generates, and compared with the binary's before anything runs.
extern const char cohort_plugin_abi[];
}

namespace cohort {
/// Names of the two symbols above, as dlsym looks them up.
inline constexpr const char* kPluginEntrySymbol = "cohort_plugin_register";
inline constexpr const char* kPluginAbiSymbol = "cohort_plugin_abi";
}  // namespace cohort
