// Shared by the commands that run a graph (cohort run, cohort replay --graph, cohort rerun): the
// stop flag set by signals, recording the graph's topics, running with progress, and the
// warnings its components counted. The run itself is the executor's loop.
#pragma once

#include <atomic>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "framework/exec/executor.h"
#include "framework/record/run_recording.h"

namespace cohort {

/// While alive, SIGINT and SIGTERM set flag() instead of ending the process (a run then stops
/// at the next tick and finishes its files); the default handlers come back on destruction.
class StopOnSignal {
 public:
  StopOnSignal();
  ~StopOnSignal();
  StopOnSignal(const StopOnSignal&) = delete;
  StopOnSignal& operator=(const StopOnSignal&) = delete;
  const std::atomic<bool>* flag() const;
  /// Sets flag() as a signal would: a stop asked from within (a peer process that was stopped).
  /// Safe from any thread.
  void request() const;
};

/// The overrides that re-create a run, for its "cohort.run" metadata: every --set line, and
/// clock.duration when --duration was given (duration_s > 0).
std::map<std::string, std::string> overrides_of(const std::vector<std::string>& sets, double duration_s);

/// Starts recording the topics of `ex` that match `topics` (comma-separated globs; empty: all)
/// to the MCAP file `path`, with `run` as its first metadata record. On an error prints
/// "cohort COMMAND: error: ..." and returns null with `exit_code` set: 2 when no topic matches,
/// 1 when the file cannot be created.
std::unique_ptr<record::RunRecording> start_recording(const std::string& path, const std::string& topics,
                                                      const record::Metadata& run, Executor& ex,
                                                      const char* command, int& exit_code);

/// How run_graph shows a run.
struct RunDisplay {
  const char* command = "cohort";  ///< prefix of error lines: "cohort replay"
  bool progress = true;            ///< a bar or plain progress lines on stderr
  bool quiet = false;              ///< print nothing but errors and warnings
  double total_s = 0;              ///< simulated time the run will reach, for the bar [s]; 0 unknown
};

/// Runs the executor's loop with progress on stderr. When a component throws, prints
/// "COMMAND: error: ..." and returns nullopt; `recording`, if any, is finished either way when
/// the run failed (so what was recorded up to the failure is kept).
std::optional<RunResult> run_graph(Executor& ex, RunOptions options, const RunDisplay& display,
                                   record::RunRecording* recording);

/// Prints the warnings counted by components (ctx.warn) to stderr: "warning: NAME: what (xN, first
/// at T s)".
void print_warnings(const Executor& ex);

}  // namespace cohort
