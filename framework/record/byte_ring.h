// ByteRing: a bounded queue of variable-size entries in one preallocated buffer.
//
// Producers (any threads) copy an entry in under a short producer-only spin lock; the one consumer
// reads entries in place without taking any lock, and frees their space in batches. A full ring
// refuses the entry at once: producers never wait for the consumer or for the disk.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>

namespace cohort::record {

/// The fixed part of every entry; the payload follows it.
struct RingEntry {
  std::uint32_t size;     ///< payload bytes
  std::uint16_t channel;  ///< caller's channel id
  std::uint8_t kind;      ///< caller's entry kind (kPad is reserved)
  std::uint8_t reserved;
  std::int64_t time;  ///< caller's timestamp [ns]
};
static_assert(sizeof(RingEntry) == 16, "entries are 16-byte aligned");

class ByteRing {
 public:
  static constexpr std::uint8_t kPad = 0xFF;  ///< marks the unused end of the buffer

  /// capacity [bytes] is rounded up to a power of two, at least 64 KiB.
  explicit ByteRing(std::size_t capacity);
  ~ByteRing();
  ByteRing(const ByteRing&) = delete;
  ByteRing& operator=(const ByteRing&) = delete;

  std::size_t capacity() const { return capacity_; }
  /// Largest payload an entry can carry [bytes].
  std::size_t max_payload() const { return capacity_ / 4; }

  /// Appends an entry unless the ring is full or `open` is false; true if appended. Thread-safe.
  /// `open` is read under the producer lock, so a close() cannot race with an append.
  bool try_put(std::uint8_t kind, std::uint16_t channel, std::int64_t time, const void* data, std::size_t n);
  /// Refuses every later try_put(); entries appended before stay readable.
  void close();
  bool closed() const { return closed_.load(std::memory_order_acquire); }

  /// Consumer only: calls f(const RingEntry&, const std::uint8_t* payload) for every entry
  /// present, oldest first, then frees their space. Returns the number of entries.
  template <class F>
  std::size_t drain(F&& f) {
    const std::uint64_t head = head_.load(std::memory_order_acquire);
    std::uint64_t tail = tail_.load(std::memory_order_relaxed);
    std::size_t count = 0;
    while (tail != head) {
      const std::size_t at = static_cast<std::size_t>(tail & (capacity_ - 1));
      const auto* e = reinterpret_cast<const RingEntry*>(buffer_ + at);
      if (e->kind == kPad) {
        tail += capacity_ - at;
        continue;
      }
      f(*e, buffer_ + at + sizeof(RingEntry));
      tail += entry_bytes(e->size);
      ++count;
      // Free space as we go in large steps, so a slow batch does not starve producers.
      if ((count & 1023) == 0) tail_.store(tail, std::memory_order_release);
    }
    tail_.store(tail, std::memory_order_release);
    return count;
  }

 private:
  static std::size_t entry_bytes(std::size_t payload) {
    return (sizeof(RingEntry) + payload + 15) & ~std::size_t{15};
  }

  std::size_t capacity_;
  std::uint8_t* buffer_ = nullptr;  // capacity_ bytes inside the mapping
  void* mapping_ = nullptr;
  std::size_t mapping_size_ = 0;
  // Producers' lock: a spin lock, because the critical section is one memcpy and releasing a
  // std::mutex cost more than the copy (measured, record_bench).
  std::atomic_flag producers_ = ATOMIC_FLAG_INIT;
  std::atomic<bool> closed_{false};
  alignas(64) std::atomic<std::uint64_t> head_{0};  // bytes ever appended (producers)
  std::uint64_t cached_tail_ = 0;                   // producers' last view of tail_
  alignas(64) std::atomic<std::uint64_t> tail_{0};  // bytes ever freed (consumer)
};

}  // namespace cohort::record
