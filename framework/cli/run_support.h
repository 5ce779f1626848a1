// Shared by the commands that run a graph (cohort run, cohort replay --graph): recording its
// topics, the overrides that re-create it, and the warnings its components counted.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "framework/exec/executor.h"
#include "framework/record/run_recording.h"

namespace cohort {

/// The overrides that re-create a run, for its "cohort.run" metadata: every --set line, and
/// clock.duration when --duration was given (duration_s > 0).
std::map<std::string, std::string> overrides_of(const std::vector<std::string>& sets, double duration_s);

/// Records the topics of `ex` that match `topics` (comma-separated globs; empty: all) to the MCAP
/// file `path` through the executor's publish taps, with `run` as its first metadata record.
/// Throws std::invalid_argument when no topic matches, and RecordError when the file cannot be
/// created.
std::unique_ptr<record::RunRecording> record_topics(const std::string& path, const std::string& topics,
                                                    const record::Metadata& run, Executor& ex);

/// Prints the warnings counted by components (ctx.warn) to stderr: "warning: NAME: what (xN, first
/// at T s)".
void print_warnings(const Executor& ex);

}  // namespace cohort
