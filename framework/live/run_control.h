// The live services' hold on the run loop: pause, resume, step and rate. Services call it from
// the server thread; the run loop consults before_tick() before each tick (wired into the
// executor's RunOptions::gate by the CLI).
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <string>

namespace cohort::live {

class RunControl {
 public:
  /// `rate`: the run's pace [simulated s per wall s] (0: as fast as possible); `rate_fixed`: a
  /// wall-clock run, whose rate cannot change; `stop`: the run's stop flag (may be null).
  RunControl(double rate, bool rate_fixed, const std::atomic<bool>* stop);

  /// Loop thread, before the tick at now_ns [ns]. Blocks while the run is paused (until resume,
  /// step, release or *stop, which it checks every 50 ms); sets `rate` when a new one was asked
  /// for; returns true when pacing must restart at this tick (after a pause, a step or a new rate).
  /// When nothing was asked for it costs one atomic load.
  bool before_tick(std::int64_t now_ns, double& rate);

  void pause();
  void resume();
  /// Runs `ticks` (>= 1) more ticks, then pauses (a running run pauses after them too).
  void step(std::uint64_t ticks);
  /// Paces the run at `rate` (>= 0, finite; 0: as fast as possible) from the next tick; false
  /// with a reason when refused (a wall-clock run, or a bad value).
  bool set_rate(double rate, std::string& error);
  /// The loop never blocks again: the server is going away.
  void release();

  struct State {
    bool paused = false;
    double rate = 0;               ///< [simulated s per wall s]
    std::int64_t time_ns = 0;      ///< time of the latest tick started [ns]
    std::uint64_t steps_left = 0;  ///< ticks still to run before pausing
  };
  State state() const;
  /// Time of the latest tick the loop started [ns] (any thread).
  std::int64_t now_ns() const { return now_ns_.load(std::memory_order_relaxed); }

 private:
  void raise();  // sets attention_ from the flags; mutex held
  bool stopping() const { return released_ || (stop_ && stop_->load(std::memory_order_relaxed)); }

  const bool rate_fixed_;
  const std::atomic<bool>* stop_;
  std::atomic<bool> attention_{false};  // something for before_tick to do
  std::atomic<std::int64_t> now_ns_{0};
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  bool paused_ = false;
  bool released_ = false;
  bool rate_changed_ = false;
  double rate_ = 0;
  std::uint64_t steps_left_ = 0;
};

}  // namespace cohort::live
