// Wakeup: how Cyclone's listener threads tell a waiting thread of cohort that samples arrived.
#pragma once

#include <chrono>
#include <condition_variable>
#include <mutex>

namespace cohort::dds {

class Wakeup {
 public:
  /// Marks something pending and wakes a waiter (any thread).
  void notify() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      pending_ = true;
    }
    cv_.notify_one();
  }
  /// Waits until something is pending, at most `timeout`, and clears it; true if it was.
  bool wait(std::chrono::nanoseconds timeout) {
    std::unique_lock<std::mutex> lock(mutex_);
    const bool got = cv_.wait_for(lock, timeout, [this] { return pending_; });
    pending_ = false;
    return got;
  }

 private:
  std::mutex mutex_;
  std::condition_variable cv_;
  bool pending_ = false;
};

}  // namespace cohort::dds
