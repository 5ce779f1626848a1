#include "framework/record/compression.h"

#include <lz4frame.h>
#include <zstd.h>

#include <stdexcept>

namespace cohort::record {

const char* mcap_name(Compression c) {
  switch (c) {
    case Compression::None: return "";
    case Compression::Lz4: return "lz4";
    case Compression::Zstd: return "zstd";
  }
  return "";
}

std::optional<Compression> parse_compression(std::string_view s) {
  if (s.empty() || s == "none") return Compression::None;
  if (s == "lz4") return Compression::Lz4;
  if (s == "zstd") return Compression::Zstd;
  return std::nullopt;
}

namespace {
LZ4F_preferences_t lz4_prefs(std::size_t n) {
  LZ4F_preferences_t p{};
  p.frameInfo.blockSizeID = LZ4F_max64KB;  // small decoder buffers; same speed and ratio here
  p.frameInfo.blockMode = LZ4F_blockIndependent;
  p.frameInfo.contentSize = n;  // lets readers check the size before decompressing
  p.compressionLevel = 0;       // the fast default
  return p;
}
}  // namespace

Compressor::Compressor(Compression c, int level) : kind_(c), level_(level) {
  if (c == Compression::Lz4) {
    LZ4F_cctx* ctx = nullptr;
    if (LZ4F_isError(LZ4F_createCompressionContext(&ctx, LZ4F_VERSION)))
      throw std::runtime_error("lz4: cannot create a compression context");
    lz4_ = ctx;
  } else if (c == Compression::Zstd) {
    zstd_ = ZSTD_createCCtx();
    if (zstd_ == nullptr) throw std::runtime_error("zstd: cannot create a compression context");
  }
}

Compressor::~Compressor() {
  if (lz4_ != nullptr) LZ4F_freeCompressionContext(static_cast<LZ4F_cctx*>(lz4_));
  if (zstd_ != nullptr) ZSTD_freeCCtx(static_cast<ZSTD_CCtx*>(zstd_));
}

std::size_t Compressor::compress(const std::uint8_t* src, std::size_t n, ByteBuffer& out) {
  const std::size_t start = out.size();
  switch (kind_) {
    case Compression::None: out.bytes(src, n); return n;
    case Compression::Lz4: {
      auto* ctx = static_cast<LZ4F_cctx*>(lz4_);
      const LZ4F_preferences_t prefs = lz4_prefs(n);
      const std::size_t cap = LZ4F_HEADER_SIZE_MAX + LZ4F_compressBound(n, &prefs);
      std::uint8_t* dst = out.extend(cap);
      std::size_t used = LZ4F_compressBegin(ctx, dst, cap, &prefs);
      if (!LZ4F_isError(used)) {
        const std::size_t body = LZ4F_compressUpdate(ctx, dst + used, cap - used, src, n, nullptr);
        if (LZ4F_isError(body)) {
          used = body;
        } else {
          used += body;
          const std::size_t tail = LZ4F_compressEnd(ctx, dst + used, cap - used, nullptr);
          used = LZ4F_isError(tail) ? tail : used + tail;
        }
      }
      if (LZ4F_isError(used)) {
        out.resize(start);
        throw std::runtime_error(std::string("lz4: ") + LZ4F_getErrorName(used));
      }
      out.resize(start + used);
      return used;
    }
    case Compression::Zstd: {
      const std::size_t cap = ZSTD_compressBound(n);
      std::uint8_t* dst = out.extend(cap);
      const std::size_t used = ZSTD_compressCCtx(static_cast<ZSTD_CCtx*>(zstd_), dst, cap, src, n, level_);
      if (ZSTD_isError(used)) {
        out.resize(start);
        throw std::runtime_error(std::string("zstd: ") + ZSTD_getErrorName(used));
      }
      out.resize(start + used);
      return used;
    }
  }
  return 0;
}

Decompressor::Decompressor() {
  LZ4F_dctx* ctx = nullptr;
  if (!LZ4F_isError(LZ4F_createDecompressionContext(&ctx, LZ4F_VERSION))) lz4_ = ctx;
  zstd_ = ZSTD_createDCtx();
}

Decompressor::~Decompressor() {
  if (lz4_ != nullptr) LZ4F_freeDecompressionContext(static_cast<LZ4F_dctx*>(lz4_));
  if (zstd_ != nullptr) ZSTD_freeDCtx(static_cast<ZSTD_DCtx*>(zstd_));
}

bool Decompressor::decompress(std::string_view compression, const std::uint8_t* src, std::size_t n,
                              std::uint64_t expected, std::uint64_t max_bytes, ByteBuffer& out,
                              std::string& error) {
  out.clear();
  if (expected > max_bytes) {
    error = "declared uncompressed size " + std::to_string(expected) + " bytes is above the limit of " +
            std::to_string(max_bytes) + " bytes";
    return false;
  }
  if (compression == "lz4") {
    // An LZ4 block expands at most ~255 times; a larger claim is a corrupt size field.
    if (expected > 255 * static_cast<std::uint64_t>(n) + 65536) {
      error = "declared uncompressed size " + std::to_string(expected) + " bytes is impossible for " +
              std::to_string(n) + " bytes of lz4";
      return false;
    }
    auto* ctx = static_cast<LZ4F_dctx*>(lz4_);
    if (ctx == nullptr) {
      error = "lz4: no decompression context";
      return false;
    }
    LZ4F_resetDecompressionContext(ctx);
    out.resize(expected);
    std::size_t in_pos = 0, out_pos = 0;
    for (;;) {
      std::size_t in_len = n - in_pos;
      std::size_t out_len = expected - out_pos;
      const std::size_t hint =
          LZ4F_decompress(ctx, out.data() + out_pos, &out_len, src + in_pos, &in_len, nullptr);
      if (LZ4F_isError(hint)) {
        error = std::string("lz4: ") + LZ4F_getErrorName(hint);
        out.clear();
        return false;
      }
      in_pos += in_len;
      out_pos += out_len;
      if (hint == 0) break;  // frame complete
      if (in_len == 0 && out_len == 0) {
        error =
            in_pos >= n ? "lz4: the frame ends early" : "lz4: decompresses to more than the declared size";
        out.clear();
        return false;
      }
    }
    if (out_pos != expected) {
      error = "lz4: decompressed to " + std::to_string(out_pos) + " bytes, the chunk declares " +
              std::to_string(expected);
      out.clear();
      return false;
    }
    return true;
  }
  if (compression == "zstd") {
    auto* ctx = static_cast<ZSTD_DCtx*>(zstd_);
    if (ctx == nullptr) {
      error = "zstd: no decompression context";
      return false;
    }
    const unsigned long long frame = ZSTD_getFrameContentSize(src, n);
    if (frame == ZSTD_CONTENTSIZE_ERROR) {
      error = "zstd: not a zstd frame";
      return false;
    }
    if (frame != ZSTD_CONTENTSIZE_UNKNOWN && frame != expected) {
      error = "zstd: the frame holds " + std::to_string(frame) + " bytes, the chunk declares " +
              std::to_string(expected);
      return false;
    }
    out.resize(expected);
    const std::size_t got = ZSTD_decompressDCtx(ctx, out.data(), expected, src, n);
    if (ZSTD_isError(got) || got != expected) {
      error = ZSTD_isError(got) ? std::string("zstd: ") + ZSTD_getErrorName(got)
                                : "zstd: decompressed to " + std::to_string(got) +
                                      " bytes, the chunk declares " + std::to_string(expected);
      out.clear();
      return false;
    }
    return true;
  }
  error = "unsupported compression \"" + std::string(compression) + "\"";
  return false;
}

}  // namespace cohort::record
