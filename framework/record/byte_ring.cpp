#include "framework/record/byte_ring.h"

#include <sys/mman.h>

#include <cstring>
#include <new>
#include <thread>

namespace cohort::record {
namespace {
// Holds an atomic_flag as a lock for one scope.
class SpinGuard {
 public:
  explicit SpinGuard(std::atomic_flag& f) : f_(f) {
    while (f_.test_and_set(std::memory_order_acquire)) std::this_thread::yield();
  }
  ~SpinGuard() { f_.clear(std::memory_order_release); }
  SpinGuard(const SpinGuard&) = delete;
  SpinGuard& operator=(const SpinGuard&) = delete;

 private:
  std::atomic_flag& f_;
};
}  // namespace

ByteRing::ByteRing(std::size_t capacity) {
  std::size_t c = 64 * 1024;
  while (c < capacity) c *= 2;
  capacity_ = c;
  // Mapped on a 2 MiB boundary and offered huge pages, then touched once: page faults are costly
  // (tens of microseconds each in a VM) and would otherwise hit push() on the ring's first lap.
  constexpr std::size_t kHuge = 2u << 20;
  mapping_size_ = c + kHuge;
  mapping_ = ::mmap(nullptr, mapping_size_, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (mapping_ == MAP_FAILED) throw std::bad_alloc();
  const auto base = reinterpret_cast<std::uintptr_t>(mapping_);
  buffer_ = reinterpret_cast<std::uint8_t*>((base + kHuge - 1) & ~(kHuge - 1));
  if (c >= kHuge) ::madvise(buffer_, c, MADV_HUGEPAGE);  // advice only: fine if refused
  std::memset(buffer_, 0, c);
}

ByteRing::~ByteRing() {
  ::munmap(mapping_, mapping_size_);
}

bool ByteRing::try_put(std::uint8_t kind, std::uint16_t channel, std::int64_t time, const void* data,
                       std::size_t n) {
  if (n > max_payload()) return false;
  const std::size_t need = entry_bytes(n);
  SpinGuard lock(producers_);
  if (closed_.load(std::memory_order_relaxed)) return false;
  const std::uint64_t head = head_.load(std::memory_order_relaxed);
  const std::size_t at = static_cast<std::size_t>(head & (capacity_ - 1));
  const std::size_t to_end = capacity_ - at;
  const std::size_t total = need <= to_end ? need : to_end + need;  // pad to the end if it does not fit
  if (head + total - cached_tail_ > capacity_) {
    cached_tail_ = tail_.load(std::memory_order_acquire);
    if (head + total - cached_tail_ > capacity_) return false;
  }
  std::uint8_t* p = buffer_ + at;
  if (need > to_end) {
    RingEntry pad{static_cast<std::uint32_t>(to_end - sizeof(RingEntry)), 0, kPad, 0, 0};
    std::memcpy(p, &pad, sizeof pad);
    p = buffer_;
  }
  RingEntry e{static_cast<std::uint32_t>(n), channel, kind, 0, time};
  std::memcpy(p, &e, sizeof e);
  if (n != 0) std::memcpy(p + sizeof e, data, n);
  head_.store(head + total, std::memory_order_release);
  return true;
}

void ByteRing::close() {
  SpinGuard lock(producers_);
  closed_.store(true, std::memory_order_release);
}

}  // namespace cohort::record
