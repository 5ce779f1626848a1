// `cohort check` on a graph with process tags: the split it describes can run.
#pragma once

#include "framework/core/graph_spec.h"
#include "framework/core/registry.h"

namespace cohort {

/// True when no component has a `process:` tag (nothing to check).
bool untagged(const GraphSpec& spec);

/// Checks the split of a validated graph into processes: every topic read across processes has a
/// registered message type with an IDL (so it can be a DDS topic), no process exports more topics
/// than a lockstep status carries, and every process's part keeps the whole graph's step order
/// (the split cannot make an algebraic loop, framework/exec/partition.h). Prints each problem as
/// "FILE: error: ..." to stderr and, when there is none, one line naming the processes to stdout.
bool check_partition(const GraphSpec& spec, const Registry& registry);

}  // namespace cohort
