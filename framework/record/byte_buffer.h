// Growable byte buffers for building MCAP records, and a bounds-checked reader for parsing them.
// MCAP integers are little endian; so is every machine cohort builds for (checked in crc32.cpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <map>
#include <memory>
#include <string>
#include <string_view>

namespace cohort::record {

/// A byte vector that grows without zero-filling: appending a message costs one memcpy.
class ByteBuffer {
 public:
  ByteBuffer() = default;
  ByteBuffer(ByteBuffer&&) noexcept = default;
  ByteBuffer& operator=(ByteBuffer&&) noexcept = default;

  const std::uint8_t* data() const { return data_.get(); }
  std::uint8_t* data() { return data_.get(); }
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  void clear() { size_ = 0; }
  /// Ensures room for n bytes in total without reallocating.
  void reserve(std::size_t n);
  /// Grows the size by n bytes and returns where they start; their content is unspecified.
  std::uint8_t* extend(std::size_t n) {
    if (size_ + n > capacity_) reserve(grow_target(size_ + n));
    std::uint8_t* at = data_.get() + size_;
    size_ += n;
    return at;
  }
  /// Sets the size to n (n <= size(), or new bytes are unspecified).
  void resize(std::size_t n) {
    if (n > capacity_) reserve(grow_target(n));
    size_ = n;
  }

  void bytes(const void* p, std::size_t n) {
    if (n != 0) std::memcpy(extend(n), p, n);
  }
  void u8(std::uint8_t v) { *extend(1) = v; }
  void u16(std::uint16_t v) { std::memcpy(extend(2), &v, 2); }
  void u32(std::uint32_t v) { std::memcpy(extend(4), &v, 4); }
  void u64(std::uint64_t v) { std::memcpy(extend(8), &v, 8); }
  /// MCAP String: uint32 byte length, then the bytes.
  void str(std::string_view s) {
    u32(static_cast<std::uint32_t>(s.size()));
    bytes(s.data(), s.size());
  }
  /// MCAP Map<string, string>: uint32 byte length of the entries, then key, value, ...
  void string_map(const std::map<std::string, std::string>& m);

  /// Overwrites 8 bytes at `at` (a length written before its content was known).
  void patch_u64(std::size_t at, std::uint64_t v) { std::memcpy(data_.get() + at, &v, 8); }
  void patch_u32(std::size_t at, std::uint32_t v) { std::memcpy(data_.get() + at, &v, 4); }

 private:
  std::size_t grow_target(std::size_t need) const {
    std::size_t c = capacity_ < 256 ? 256 : capacity_;
    while (c < need) c *= 2;
    return c;
  }
  std::unique_ptr<std::uint8_t[]> data_;
  std::size_t size_ = 0;
  std::size_t capacity_ = 0;
};

/// Reads fields from a record's content. Every read checks the remaining length; after the first
/// failure ok() is false and every further read returns zero or empty values.
class ByteReader {
 public:
  ByteReader(const std::uint8_t* data, std::size_t size) : p_(data), left_(size) {}

  bool ok() const { return ok_; }
  std::size_t left() const { return left_; }
  const std::uint8_t* here() const { return p_; }

  std::uint8_t u8() { return fixed<std::uint8_t>(); }
  std::uint16_t u16() { return fixed<std::uint16_t>(); }
  std::uint32_t u32() { return fixed<std::uint32_t>(); }
  std::uint64_t u64() { return fixed<std::uint64_t>(); }
  /// An MCAP String; its length is checked against the bytes left, so it never over-allocates.
  std::string str() {
    const std::uint32_t n = u32();
    if (!need(n)) return {};
    std::string s(reinterpret_cast<const char*>(p_), n);
    skip(n);
    return s;
  }
  /// n raw bytes as a view into the record (empty on failure).
  const std::uint8_t* take(std::size_t n) {
    if (!need(n)) return nullptr;
    const std::uint8_t* at = p_;
    skip(n);
    return at;
  }
  std::map<std::string, std::string> string_map();
  void skip(std::size_t n) {
    if (!need(n)) return;
    p_ += n;
    left_ -= n;
  }
  /// Marks the read failed (a field held an impossible value).
  void fail() { ok_ = false; }

 private:
  bool need(std::size_t n) {
    if (!ok_ || n > left_) ok_ = false;
    return ok_;
  }
  template <class T>
  T fixed() {
    T v = 0;
    if (!need(sizeof(T))) return v;
    std::memcpy(&v, p_, sizeof(T));
    p_ += sizeof(T);
    left_ -= sizeof(T);
    return v;
  }
  const std::uint8_t* p_;
  std::size_t left_;
  bool ok_ = true;
};

}  // namespace cohort::record
