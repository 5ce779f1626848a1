// Chunk compression: none, lz4 (the LZ4 frame format) and zstd, as MCAP names them.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "framework/record/byte_buffer.h"

namespace cohort::record {

enum class Compression { None, Lz4, Zstd };

/// The name MCAP stores in Chunk records: "", "lz4" or "zstd".
const char* mcap_name(Compression c);
/// Parses a user's choice: "none", "lz4" or "zstd" (also "" for none).
std::optional<Compression> parse_compression(std::string_view s);

/// Compresses chunks with one reusable library context (no allocation per chunk).
class Compressor {
 public:
  /// level: zstd level (1..19); lz4 uses its fast default and ignores it.
  Compressor(Compression c, int level);
  ~Compressor();
  Compressor(const Compressor&) = delete;
  Compressor& operator=(const Compressor&) = delete;

  Compression kind() const { return kind_; }
  /// Appends the compressed form of n bytes at src to out; returns the compressed size [bytes].
  /// Throws std::runtime_error if the library fails (only on allocation failure in practice).
  std::size_t compress(const std::uint8_t* src, std::size_t n, ByteBuffer& out);

 private:
  Compression kind_;
  int level_;
  void* lz4_ = nullptr;   // LZ4F_cctx*
  void* zstd_ = nullptr;  // ZSTD_CCtx*
};

/// Decompresses chunks; every size is checked before anything is allocated.
class Decompressor {
 public:
  Decompressor();
  ~Decompressor();
  Decompressor(const Decompressor&) = delete;
  Decompressor& operator=(const Decompressor&) = delete;

  /// Decompresses n bytes at src, named by MCAP `compression` ("lz4", "zstd"), into out, which
  /// must end up exactly `expected` bytes long. expected above max_bytes is refused. On failure
  /// returns false and says why in `error`.
  bool decompress(std::string_view compression, const std::uint8_t* src, std::size_t n,
                  std::uint64_t expected, std::uint64_t max_bytes, ByteBuffer& out, std::string& error);

 private:
  void* lz4_ = nullptr;   // LZ4F_dctx*
  void* zstd_ = nullptr;  // ZSTD_DCtx*
};

}  // namespace cohort::record
