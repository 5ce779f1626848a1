// Random-access byte sources the MCAP reader reads from: a file (pread) or bytes in memory.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace cohort::record {

class Source {
 public:
  virtual ~Source() = default;
  /// Total size [bytes].
  virtual std::uint64_t size() const = 0;
  /// Copies n bytes at offset into dst; false if they are not all there (or the read fails).
  virtual bool read(std::uint64_t offset, std::size_t n, std::uint8_t* dst) = 0;
};

/// Opens path for reading; nullptr with `error` set if it cannot.
std::unique_ptr<Source> open_file_source(const std::string& path, std::string& error);
/// A source over a copy of bytes (tests, and recordings already in memory).
std::unique_ptr<Source> memory_source(std::vector<std::uint8_t> bytes);

}  // namespace cohort::record
