#include "framework/live/run_control.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace cohort::live {

RunControl::RunControl(double rate, bool rate_fixed, const std::atomic<bool>* stop)
    : rate_fixed_(rate_fixed), stop_(stop), rate_(rate) {}

void RunControl::raise() {
  attention_.store(!released_ && (paused_ || rate_changed_ || seek_pending_ || seeking_.load()),
                   std::memory_order_release);
}

void RunControl::take_rate(double& rate, GateAction& a) {
  if (!rate_changed_) return;
  rate = rate_;
  rate_changed_ = false;
  a.repace = true;
}

GateAction RunControl::take_seek(GateAction a) {
  a.seek_ns = seek_target_ns_;
  a.repace = true;
  seek_pending_ = false;
  taken_ticket_ = asked_ticket_;
  seeking_.store(true, std::memory_order_relaxed);
  raise();
  return a;
}

GateAction RunControl::before_tick(std::int64_t now_ns, double& rate) {
  if (!attention_.load(std::memory_order_acquire)) {
    now_ns_.store(now_ns, std::memory_order_relaxed);
    return {};
  }
  std::unique_lock<std::mutex> lock(mutex_);
  GateAction a;
  take_rate(rate, a);
  while (held()) {
    wake_.wait_for(lock, std::chrono::milliseconds(50));
    a.repace = true;
  }
  if (seek_pending_ && !released_) return take_seek(a);
  if (paused_ && steps_left_ > 0) {
    --steps_left_;
    a.repace = true;  // a stepped tick runs at once
  }
  take_rate(rate, a);  // asked for while paused
  now_ns_.store(now_ns, std::memory_order_relaxed);
  raise();
  return a;
}

void RunControl::pause() {
  std::lock_guard<std::mutex> lock(mutex_);
  paused_ = true;
  steps_left_ = 0;
  raise();
}

void RunControl::resume() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    paused_ = false;
    steps_left_ = 0;
    raise();
  }
  wake_.notify_all();
}

void RunControl::step(std::uint64_t ticks) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    paused_ = true;
    steps_left_ = ticks;
    raise();
  }
  wake_.notify_all();
}

bool RunControl::set_rate(double rate, std::string& error) {
  if (rate_fixed_) {
    error = "a wall-clock run keeps rate 1";
    return false;
  }
  if (!std::isfinite(rate) || rate < 0) {
    error = "rate must be a finite number >= 0 (0: as fast as possible)";
    return false;
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    rate_ = rate;
    rate_changed_ = true;
    raise();
  }
  wake_.notify_all();
  return true;
}

void RunControl::release() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    released_ = true;
    raise();
  }
  wake_.notify_all();
}

void RunControl::allow_seek(std::int64_t start_ns, std::int64_t end_ns, std::string why_not_backwards) {
  seek_allowed_ = true;
  seek_start_ns_ = start_ns;
  seek_end_ns_ = end_ns;
  why_not_backwards_ = std::move(why_not_backwards);
}

std::uint64_t RunControl::seek(std::int64_t t_ns, std::string& error) {
  if (!seek_allowed_) {
    error = "this run cannot seek (only a replay can: cohort replay --live)";
    return 0;
  }
  if (t_ns < seek_start_ns_ || t_ns > seek_end_ns_) {
    error = "time_ns " + std::to_string(t_ns) + " is outside the replay, " + std::to_string(seek_start_ns_) +
            " .. " + std::to_string(seek_end_ns_) + " ns";
    return 0;
  }
  std::uint64_t ticket = 0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    // Behind what the run has reached, or will reach with a seek already under way.
    std::int64_t ahead = now_ns();
    if (seek_pending_ || seeking_.load()) ahead = std::max(ahead, seek_target_ns_);
    if (t_ns < ahead && !why_not_backwards_.empty()) {
      error = why_not_backwards_;
      return 0;
    }
    seek_pending_ = true;
    seek_target_ns_ = t_ns;
    ticket = ++asked_ticket_;
    raise();
  }
  wake_.notify_all();
  return ticket;
}

void RunControl::seek_done(std::int64_t reached_ns) {
  std::lock_guard<std::mutex> lock(mutex_);
  seeking_.store(false, std::memory_order_relaxed);
  now_ns_.store(reached_ns, std::memory_order_relaxed);
  reached_ns_.store(reached_ns, std::memory_order_relaxed);
  done_ticket_.store(taken_ticket_, std::memory_order_release);
  raise();
}

RunControl::State RunControl::state() const {
  std::lock_guard<std::mutex> lock(mutex_);
  State s;
  s.paused = paused_;
  s.rate = rate_;
  s.time_ns = now_ns();
  s.steps_left = steps_left_;
  return s;
}

}  // namespace cohort::live
