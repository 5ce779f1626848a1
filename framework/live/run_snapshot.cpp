#include "framework/live/run_snapshot.h"

namespace cohort::live {

void SnapshotExchange::publish(RunSnapshot& s) {
  s.taken = true;
  requested_.store(false, std::memory_order_relaxed);
  std::lock_guard<std::mutex> lock(mutex_);
  std::swap(held_, s);
}

RunSnapshot SnapshotExchange::latest() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return held_;
}

}  // namespace cohort::live
