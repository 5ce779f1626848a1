// CRC-32 as MCAP uses it (the zlib / IEEE 802.3 polynomial, reflected, 0xEDB88320).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace cohort::record {

/// A running CRC-32: feed bytes with update(), read the checksum with value() at any point.
class Crc32 {
 public:
  /// Adds n bytes at data to the checksum.
  void update(const void* data, std::size_t n);
  /// The CRC-32 of every byte fed so far (0 for no bytes).
  std::uint32_t value() const { return state_ ^ 0xFFFFFFFFu; }

 private:
  std::uint32_t state_ = 0xFFFFFFFFu;
};

/// The CRC-32 of n bytes at data.
std::uint32_t crc32(const void* data, std::size_t n);
/// The same, always through the portable tables (the reference the fast path is tested against).
std::uint32_t crc32_tables(const void* data, std::size_t n);
/// A checksum as people read it: "0x1A2B3C4D".
std::string crc_text(std::uint32_t v);

}  // namespace cohort::record
