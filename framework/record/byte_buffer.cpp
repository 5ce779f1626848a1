#include "framework/record/byte_buffer.h"

namespace cohort::record {

void ByteBuffer::reserve(std::size_t n) {
  if (n <= capacity_) return;
  std::unique_ptr<std::uint8_t[]> bigger(new std::uint8_t[n]);
  if (size_ != 0) std::memcpy(bigger.get(), data_.get(), size_);
  data_ = std::move(bigger);
  capacity_ = n;
}

void ByteBuffer::string_map(const std::map<std::string, std::string>& m) {
  std::size_t n = 0;
  for (const auto& [k, v] : m) n += 8 + k.size() + v.size();
  u32(static_cast<std::uint32_t>(n));
  for (const auto& [k, v] : m) {
    str(k);
    str(v);
  }
}

std::map<std::string, std::string> ByteReader::string_map() {
  std::map<std::string, std::string> m;
  const std::uint32_t n = u32();
  const std::uint8_t* body = take(n);
  if (body == nullptr) return m;
  ByteReader r(body, n);
  while (r.ok() && r.left() > 0) {
    std::string k = r.str();
    std::string v = r.str();
    if (r.ok()) m.emplace(std::move(k), std::move(v));
  }
  if (!r.ok()) fail();
  return m;
}

}  // namespace cohort::record
