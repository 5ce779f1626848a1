// The live services' hold on the run loop: pause, resume, step, rate and seek. Services call it
// from the server thread; the run loop consults before_tick() before each tick (wired into the
// executor's RunOptions::gate, or the dry replay's, by the CLI).
//
// Time: now_ns() is the time of the latest tick the loop started (a held loop has not started
// the tick it waits before), or, after a seek, the time the seek reached.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <string>

#include "framework/core/run_gate.h"

namespace cohort::live {

class RunControl {
 public:
  /// `rate`: the run's pace [simulated s per wall s] (0: as fast as possible); `rate_fixed`: a
  /// wall-clock run, whose rate cannot change; `stop`: the run's stop flag (may be null).
  RunControl(double rate, bool rate_fixed, const std::atomic<bool>* stop);

  /// Loop thread, before the tick at now_ns [ns]. Blocks while the run is paused (until resume,
  /// step, seek, release or *stop, which it checks every 50 ms); sets `rate` when a new one was
  /// asked for. Returns whether pacing must restart at this tick (after a pause, a step or a new
  /// rate) and, when a seek was asked for, its time: the loop then seeks, calls seek_done() and
  /// consults before_tick() again. When nothing was asked for it costs one atomic load.
  GateAction before_tick(std::int64_t now_ns, double& rate);

  void pause();
  void resume();
  /// Runs `ticks` (>= 1) more ticks, then pauses (a running run pauses after them too).
  void step(std::uint64_t ticks);
  /// Paces the run at `rate` (>= 0, finite; 0: as fast as possible) from the next tick; false
  /// with a reason when refused (a wall-clock run, or a bad value).
  bool set_rate(double rate, std::string& error);
  /// The loop never blocks again: the server is going away.
  void release();

  // --- seeking (cohort replay --live) ------------------------------------------------------
  /// Allows seeks to times in [start_ns, end_ns] [ns]; a seek behind the time reached is refused
  /// with `why_not_backwards` unless that is empty (a run that records cannot go back).
  void allow_seek(std::int64_t start_ns, std::int64_t end_ns, std::string why_not_backwards = "");
  bool seek_allowed() const { return seek_allowed_; }
  std::int64_t seek_start_ns() const { return seek_start_ns_; }
  std::int64_t seek_end_ns() const { return seek_end_ns_; }
  /// Server thread: asks the loop to seek to t_ns [ns] (a later ask replaces one not yet taken).
  /// Returns a ticket (> 0) for seek_finished(), or 0 with a reason when refused.
  std::uint64_t seek(std::int64_t t_ns, std::string& error);
  /// Loop thread: the seek that before_tick() returned is done; the run stands at reached_ns.
  void seek_done(std::int64_t reached_ns);
  /// The seek with this ticket (or a later one) is done. Any thread.
  bool seek_finished(std::uint64_t ticket) const {
    return done_ticket_.load(std::memory_order_acquire) >= ticket;
  }
  /// The loop is carrying out a seek (it took one and has not called seek_done() yet).
  bool seeking() const { return seeking_.load(std::memory_order_relaxed); }
  /// Where the latest seek done left the run [ns].
  std::int64_t seek_reached_ns() const { return reached_ns_.load(std::memory_order_relaxed); }

  /// Something for before_tick to do beyond letting the tick run (any thread; one atomic load).
  bool attention() const { return attention_.load(std::memory_order_relaxed); }

  struct State {
    bool paused = false;
    double rate = 0;               ///< [simulated s per wall s]
    std::int64_t time_ns = 0;      ///< now_ns()
    std::uint64_t steps_left = 0;  ///< ticks still to run before pausing
  };
  State state() const;
  /// Time of the latest tick the loop started, or that a seek reached [ns] (any thread).
  std::int64_t now_ns() const { return now_ns_.load(std::memory_order_relaxed); }

 private:
  void raise();  // sets attention_ from the flags; mutex held
  bool stopping() const { return released_ || (stop_ && stop_->load(std::memory_order_relaxed)); }
  bool held() const { return paused_ && steps_left_ == 0 && !seek_pending_ && !stopping(); }
  GateAction take_seek(GateAction a);  // mutex held
  void take_rate(double& rate, GateAction& a);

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
  // Seeking: set by allow_seek() before the run, then read only.
  bool seek_allowed_ = false;
  std::int64_t seek_start_ns_ = 0, seek_end_ns_ = 0;
  std::string why_not_backwards_;
  // Guarded by mutex_:
  bool seek_pending_ = false;
  std::int64_t seek_target_ns_ = 0;
  std::uint64_t asked_ticket_ = 0, taken_ticket_ = 0;
  std::atomic<bool> seeking_{false};
  std::atomic<std::uint64_t> done_ticket_{0};
  std::atomic<std::int64_t> reached_ns_{0};
};

}  // namespace cohort::live
