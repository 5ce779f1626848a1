// What several benchmarks share: every component registered, and the paper's Simulation 1 graph.
#pragma once

#include "framework/core/graph_spec.h"
#include "framework/core/registry.h"

namespace cohort::bench {

/// A registry of every component this build has (register_all_components), built once.
const Registry& registry();

/// graphs/paper/sim1_convergence.yaml, loaded once; exits with status 2 after printing the errors
/// when it does not load.
const GraphSpec& sim1();

}  // namespace cohort::bench
