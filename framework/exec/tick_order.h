// The order in which a graph's components and external producers step within a tick: the
// executor's rule, also used to split a graph into processes that keep the whole graph's order.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "framework/core/graph_spec.h"

namespace cohort {

/// Names of the graph's components and external producers (an external channel's topic before
/// the dot) in step order: those without direct feedthrough first, in file order (an external
/// producer without it before the component at its ExternalSpec::position), then the others in
/// topological order of the connections, ties broken by file order (external producers with
/// feedthrough last). With GraphSpec::order set, checks that order against these rules instead
/// and returns it. `feedthrough(name)` tells whether that component or producer has direct
/// feedthrough. Throws std::invalid_argument on an algebraic loop or a bad given order.
std::vector<std::string> tick_order(const GraphSpec& spec,
                                    const std::function<bool(const std::string&)>& feedthrough);

/// Ticks between two steps of a component at rate_hz [Hz] on a clock of step_ns [ns]; a rate
/// of 0 steps every tick.
std::uint64_t period_ticks(double rate_hz, std::int64_t step_ns);

}  // namespace cohort
