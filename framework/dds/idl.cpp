#include "framework/dds/idl.h"

#include <cstdio>
#include <cstring>
#include <set>

namespace cohort::dds {
namespace {

constexpr const char* kUserDataPrefix = "cohort.idl=";
constexpr const char* kProcessPrefix = ";process=";
constexpr std::size_t kHashDigits = 16;

/// Splits IDL text as IdlBuilder writes it into its top-level definitions (one struct each,
/// wrapped in its modules).
std::vector<std::string> top_level_blocks(const std::string& idl) {
  std::vector<std::string> blocks;
  std::string current;
  int depth = 0;
  std::size_t start = 0;
  while (start < idl.size()) {
    std::size_t end = idl.find('\n', start);
    if (end == std::string::npos) end = idl.size();
    const std::string line = idl.substr(start, end - start);
    start = end + 1;
    if (line.find('{') != std::string::npos) ++depth;
    if (line.find("};") != std::string::npos) --depth;
    current += line + "\n";
    if (depth == 0) {
      blocks.push_back(std::move(current));
      current.clear();
    }
  }
  if (!current.empty()) blocks.push_back(std::move(current));
  return blocks;
}

/// Marks each struct of a block @final.
std::string with_final(const std::string& block) {
  std::string out;
  std::size_t start = 0;
  while (start < block.size()) {
    std::size_t end = block.find('\n', start);
    if (end == std::string::npos) end = block.size();
    const std::string line = block.substr(start, end - start);
    start = end + 1;
    out += line.rfind("struct ", 0) == 0 ? "@final " + line : line;
    out += '\n';
  }
  return out;
}

}  // namespace

std::string dds_idl(const std::vector<const MsgType*>& types) {
  std::set<std::string> seen;
  std::string out;
  for (const MsgType* t : types)
    for (const std::string& b : top_level_blocks(t->idl()))
      if (seen.insert(b).second) out += with_final(b);
  return out;
}

std::uint64_t idl_hash(const MsgType& type) {
  std::uint64_t h = 14695981039346656037ull;
  for (const unsigned char c : type.idl()) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

std::string idl_user_data(std::uint64_t hash, const std::string& process) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(hash));
  std::string ud = kUserDataPrefix + std::string(buf);
  if (!process.empty()) ud += kProcessPrefix + process;
  return ud;
}

std::optional<std::uint64_t> parse_idl_user_data(const void* data, std::size_t size) {
  const std::size_t prefix = std::strlen(kUserDataPrefix);
  if (!data || size < prefix + kHashDigits || std::memcmp(data, kUserDataPrefix, prefix) != 0)
    return std::nullopt;
  const char* rest = static_cast<const char*>(data) + prefix + kHashDigits;
  const std::size_t rest_size = size - prefix - kHashDigits;
  const std::size_t process_prefix = std::strlen(kProcessPrefix);
  if (rest_size > 0 &&
      (rest_size <= process_prefix || std::memcmp(rest, kProcessPrefix, process_prefix) != 0))
    return std::nullopt;
  std::uint64_t h = 0;
  const char* hex = static_cast<const char*>(data) + prefix;
  for (std::size_t i = 0; i < kHashDigits; ++i) {
    const char c = hex[i];
    int v;
    if (c >= '0' && c <= '9') {
      v = c - '0';
    } else if (c >= 'a' && c <= 'f') {
      v = c - 'a' + 10;
    } else {
      return std::nullopt;
    }
    h = h << 4 | static_cast<std::uint64_t>(v);
  }
  return h;
}

std::string parse_process_user_data(const void* data, std::size_t size) {
  if (!parse_idl_user_data(data, size)) return "";
  const std::size_t start = std::strlen(kUserDataPrefix) + kHashDigits + std::strlen(kProcessPrefix);
  if (size <= start) return "";
  return std::string(static_cast<const char*>(data) + start, size - start);
}

std::string idl_hash_hex(std::uint64_t hash) {
  char buf[24];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(hash));
  return buf;
}

std::string idl_mismatch_warning(const std::string& dds_topic, const std::string& type_name,
                                 std::uint64_t theirs, std::uint64_t ours) {
  return "DDS topic " + dds_topic + ": a writer publishes " + type_name + " with a different IDL (hash " +
         idl_hash_hex(theirs) + ", here " + idl_hash_hex(ours) +
         "); its samples are dropped (compare `cohort idl " + type_name + "` on both sides)";
}

}  // namespace cohort::dds
