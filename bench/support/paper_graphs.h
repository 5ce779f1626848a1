// What several benchmarks share: every component registered, the paper's Simulation 1 graph, and the
// helpers of their budget checks.
#pragma once

#include <string>
#include <vector>

#include "framework/core/graph_spec.h"
#include "framework/core/registry.h"

namespace cohort::bench {

/// A registry of every component this build has (register_all_components), built once.
const Registry& registry();

/// A graph of the source tree (path relative to its top); exits with status 2 after printing the
/// errors when it does not load.
GraphSpec shipped_graph(const std::string& path);

/// graphs/paper/sim1_convergence.yaml, loaded once; exits with status 2 after printing the errors
/// when it does not load.
const GraphSpec& sim1();

/// The median of v (the upper one of an even count).
double median(std::vector<double> v);

/// Removes `flag` from the command line if it is there (before Google Benchmark reads it, which
/// refuses flags it does not know); returns whether it was.
bool take_flag(int& argc, char** argv, const char* flag);

}  // namespace cohort::bench
