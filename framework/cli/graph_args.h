// What `cohort run` and `cohort launch` take to load a graph file: the file, its --set lines,
// --duration and --seed. One declaration, so that a launch hands its processes exactly what
// `cohort run` reads.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "framework/graph/loader.h"

namespace cohort {

struct GraphArgs {
  std::string graph;              ///< the graph file
  std::vector<std::string> sets;  ///< --set lines: "component.param=value" or "clock.key=value"
  double duration = 0;            ///< --duration [s]; 0: the graph's clock.duration
  long long seed = -1;            ///< --seed; -1: the graph's clock.seed
};

/// Declares GRAPH (required), --set, --duration and --seed on `cmd`, filling `a`.
void add_graph_options(CLI::App& cmd, GraphArgs& a);

/// The loader options these arguments ask for.
LoadOptions load_options(const GraphArgs& a);

}  // namespace cohort
