// What a live session serves of a graph run by an Executor (cohort run --live, cohort replay
// --graph --live, bench/live): the samples of its topics, its graph, each component's steps and
// warnings, and the gate through which the session's pause, step, rate and seek act on the run.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "framework/core/registry.h"
#include "framework/core/run_gate.h"
#include "framework/exec/executor.h"
#include "framework/live/live_session.h"

namespace cohort::live {

/// Subscribes s.feed() to every topic `ex` produces and to its external channels but those named
/// in `unfed` (channels nothing feeds), describes the graph and its connections to `s`, and has
/// the session read the components' progress on the loop thread. Call before s.start().
void serve_executor(LiveSession& s, Executor& ex, const Registry& registry,
                    const std::vector<std::string>& unfed = {});

/// The gate for RunOptions::gate: the session answers before each tick of `ex`. Both must outlive
/// the run.
std::function<GateAction(double& rate)> session_gate(LiveSession& s, const Executor& ex);

}  // namespace cohort::live
