#include "framework/live/run_control.h"

#include <chrono>
#include <cmath>

namespace cohort::live {

RunControl::RunControl(double rate, bool rate_fixed, const std::atomic<bool>* stop)
    : rate_fixed_(rate_fixed), stop_(stop), rate_(rate) {}

void RunControl::raise() {
  attention_.store(!released_ && (paused_ || rate_changed_), std::memory_order_release);
}

bool RunControl::before_tick(std::int64_t now_ns, double& rate) {
  now_ns_.store(now_ns, std::memory_order_relaxed);
  if (!attention_.load(std::memory_order_acquire)) return false;
  std::unique_lock<std::mutex> lock(mutex_);
  bool repace = false;
  if (rate_changed_) {
    rate = rate_;
    rate_changed_ = false;
    repace = true;
  }
  while (paused_ && steps_left_ == 0 && !stopping()) {
    wake_.wait_for(lock, std::chrono::milliseconds(50));
    repace = true;
  }
  if (paused_ && steps_left_ > 0) {
    --steps_left_;
    repace = true;  // a stepped tick runs at once
  }
  if (rate_changed_) {  // asked for while paused
    rate = rate_;
    rate_changed_ = false;
  }
  raise();
  return repace;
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
