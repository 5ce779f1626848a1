// One process of a graph split by its `process:` tags, as `cohort run --process` drives it:
// LockstepRun on the simulated clock, WallPeers on the wall clock.
#pragma once

#include "framework/dds/lockstep_status.h"

namespace cohort {

class SplitProcess {
 public:
  virtual ~SplitProcess() = default;
  /// The start barrier, at most timeout_s [s]: false when the run was stopped meanwhile. Throws
  /// std::runtime_error (naming the processes not seen).
  virtual bool start(double timeout_s) = 0;
  /// After the run: publishes how it ended and waits until the peers have acknowledged it.
  virtual void finish(dds::RunState end) = 0;
  /// Prints, unless quiet, what it carried over sim_s simulated seconds [s].
  virtual void report(bool quiet, double sim_s) const = 0;
};

}  // namespace cohort
