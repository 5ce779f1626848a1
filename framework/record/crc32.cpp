#include "framework/record/crc32.h"

#if defined(__x86_64__)
#include <immintrin.h>
#define COHORT_CRC_CLMUL 1
#endif

#include <array>
#include <cstdio>
#include <cstring>

namespace cohort::record {
namespace {

// Slicing-by-8 tables: table[k][b] is the CRC of byte b followed by k zero bytes. Processing eight
// bytes per step keeps the CRC well below the cost of compressing the same bytes.
using Tables = std::array<std::array<std::uint32_t, 256>, 8>;

Tables make_tables() {
  Tables t{};
  for (std::uint32_t b = 0; b < 256; ++b) {
    std::uint32_t c = b;
    for (int i = 0; i < 8; ++i) c = (c & 1u) ? (c >> 1) ^ 0xEDB88320u : c >> 1;
    t[0][b] = c;
  }
  for (std::uint32_t b = 0; b < 256; ++b)
    for (std::size_t k = 1; k < 8; ++k) t[k][b] = (t[k - 1][b] >> 8) ^ t[0][t[k - 1][b] & 0xFFu];
  return t;
}

const Tables& tables() {
  static const Tables t = make_tables();
  return t;
}

// The CRC register (pre-inverted) after n more bytes, eight at a time through the tables.
std::uint32_t update_tables(std::uint32_t c, const std::uint8_t* p, std::size_t n) {
  static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "slicing-by-8 assumes little endian");
  const Tables& t = tables();
  while (n >= 8) {
    std::uint32_t lo, hi;
    std::memcpy(&lo, p, 4);
    std::memcpy(&hi, p + 4, 4);
    lo ^= c;
    c = t[7][lo & 0xFF] ^ t[6][(lo >> 8) & 0xFF] ^ t[5][(lo >> 16) & 0xFF] ^ t[4][lo >> 24] ^
        t[3][hi & 0xFF] ^ t[2][(hi >> 8) & 0xFF] ^ t[1][(hi >> 16) & 0xFF] ^ t[0][hi >> 24];
    p += 8;
    n -= 8;
  }
  while (n-- > 0) c = (c >> 8) ^ t[0][(c ^ *p++) & 0xFFu];
  return c;
}

#if COHORT_CRC_CLMUL
// Carry-less multiplication folding (PCLMULQDQ): four 16-byte lanes are folded 64 bytes forward
// until less than 64 bytes remain, then into one lane. Folding keeps the message congruent modulo
// the CRC polynomial, so the CRC of the last lane (from a zero register) plus the tail is the
// CRC of the whole. Constants are x^e mod P, bit-reflected and shifted left by one (the
// reflected product comes out one bit low): e = 544 and 480 for 64 bytes, 160 and 96 for 16.
// Several times faster than the tables; it keeps the chunk and data-section CRCs cheap next to
// lz4.
#define COHORT_CLMUL_TARGET __attribute__((target("pclmul,sse4.1")))
COHORT_CLMUL_TARGET inline __m128i load(const std::uint8_t* q) {
  return _mm_loadu_si128(reinterpret_cast<const __m128i*>(q));
}
// x.lo * k.lo + x.hi * k.hi: moves x forward by the distance k was made for.
COHORT_CLMUL_TARGET inline __m128i fold(__m128i x, __m128i k) {
  return _mm_xor_si128(_mm_clmulepi64_si128(x, k, 0x00), _mm_clmulepi64_si128(x, k, 0x11));
}

COHORT_CLMUL_TARGET std::uint32_t update_clmul(std::uint32_t c, const std::uint8_t* p, std::size_t n) {
  __m128i x0 = _mm_xor_si128(load(p), _mm_cvtsi32_si128(static_cast<int>(c)));
  __m128i x1 = load(p + 16), x2 = load(p + 32), x3 = load(p + 48);
  p += 64;
  n -= 64;
  const __m128i k64 = _mm_set_epi64x(0x1c6e41596, 0x154442bd4);
  while (n >= 64) {
    x0 = _mm_xor_si128(fold(x0, k64), load(p));
    x1 = _mm_xor_si128(fold(x1, k64), load(p + 16));
    x2 = _mm_xor_si128(fold(x2, k64), load(p + 32));
    x3 = _mm_xor_si128(fold(x3, k64), load(p + 48));
    p += 64;
    n -= 64;
  }
  const __m128i k16 = _mm_set_epi64x(0x0ccaa009e, 0x1751997d0);
  __m128i x = _mm_xor_si128(fold(x0, k16), x1);
  x = _mm_xor_si128(fold(x, k16), x2);
  x = _mm_xor_si128(fold(x, k16), x3);
  while (n >= 16) {
    x = _mm_xor_si128(fold(x, k16), load(p));
    p += 16;
    n -= 16;
  }
  alignas(16) std::uint8_t lane[16];
  _mm_store_si128(reinterpret_cast<__m128i*>(lane), x);
  return update_tables(update_tables(0, lane, 16), p, n);
}

bool have_clmul() {
  static const bool yes = __builtin_cpu_supports("pclmul") && __builtin_cpu_supports("sse4.1");
  return yes;
}
#endif

}  // namespace

std::uint32_t crc32_tables(const void* data, std::size_t n) {
  return update_tables(0xFFFFFFFFu, static_cast<const std::uint8_t*>(data), n) ^ 0xFFFFFFFFu;
}

void Crc32::update(const void* data, std::size_t n) {
  const auto* p = static_cast<const std::uint8_t*>(data);
#if COHORT_CRC_CLMUL
  if (n >= 128 && have_clmul()) {
    state_ = update_clmul(state_, p, n);
    return;
  }
#endif
  state_ = update_tables(state_, p, n);
}

std::uint32_t crc32(const void* data, std::size_t n) {
  Crc32 c;
  c.update(data, n);
  return c.value();
}

std::string crc_text(std::uint32_t v) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%08X", v);
  return buf;
}

}  // namespace cohort::record
