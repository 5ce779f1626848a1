// Pacing simulated time to wall time: the one place that sleeps for a run loop (the executor's,
// and the dry replay of a recording's messages).
#pragma once

#include <chrono>

namespace cohort {

class Pacer {
 public:
  using Clock = std::chrono::steady_clock;
  /// rate: simulated seconds per wall second (> 0); the wall clock starts now.
  explicit Pacer(double rate) : rate_(rate), start_(Clock::now()) {}
  /// Wall time when simulated time `sim_s` after the start is due.
  Clock::time_point due(double sim_s) const {
    return start_ + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(sim_s / rate_));
  }
  /// Sleeps until simulated time `sim_s` after the start is due; returns how late it is then
  /// [s]: the sleep's overshoot, or how far behind the caller already was.
  double wait(double sim_s) const;
  /// Wall seconds since the start.
  double elapsed_s() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }
  Clock::time_point start() const { return start_; }

 private:
  double rate_;
  Clock::time_point start_;
};

}  // namespace cohort
