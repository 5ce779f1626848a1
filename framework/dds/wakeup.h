// Wakeup: how Cyclone's listener threads tell a waiting thread of cohort that samples arrived.
//
// notify() sets a flag and takes the mutex and signals the condition variable only when the
// waiter sleeps on it, so a notifier costs an atomic store while the waiter is busy or spinning.
// wait() may spin on the flag for a while before it sleeps: a wake-up through the scheduler
// costs about as much as Cyclone's own delivery, and a round trip through two processes pays it
// twice. Spinning pays only while a core is free to spin on (BM_BridgeRoundTripSpinning in
// bench/dds), so cohort itself does not spin.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>

namespace cohort::dds {

class Wakeup {
 public:
  /// Marks something pending and wakes a sleeping waiter (any thread).
  void notify() {
    pending_.store(true);
    if (sleeping_.load()) {
      std::lock_guard<std::mutex> lock(mutex_);
      cv_.notify_one();
    }
  }
  /// Clears what is pending (before taking what arrived, so nothing is missed).
  void clear() { pending_.store(false); }
  /// Waits until something is pending, at most `timeout`: first by spinning for up to `spin`,
  /// then asleep. Leaves it pending; true if it is.
  bool wait(std::chrono::nanoseconds timeout, std::chrono::nanoseconds spin = std::chrono::nanoseconds(0)) {
    if (pending_.load()) return true;
    const auto start = std::chrono::steady_clock::now();
    if (spin.count() > 0) {
      const auto until = start + (spin < timeout ? spin : timeout);
      while (std::chrono::steady_clock::now() < until)
        for (int i = 0; i < 64; ++i)
          if (pending_.load(std::memory_order_relaxed)) return true;
    }
    std::unique_lock<std::mutex> lock(mutex_);
    sleeping_.store(true);  // seq_cst with notify()'s store and load: one of the two sees the other
    const bool got = cv_.wait_until(lock, start + timeout, [this] { return pending_.load(); });
    sleeping_.store(false);
    return got;
  }

 private:
  std::atomic<bool> pending_{false};
  std::atomic<bool> sleeping_{false};
  std::mutex mutex_;
  std::condition_variable cv_;
};

}  // namespace cohort::dds
