// Every kept input and every seed through its fuzz entry: each returns (a broken property aborts).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <map>

#include "fuzz/entries.h"
#include "fuzz/seeds.h"

namespace cohort::fuzz {
namespace {

using Entry = std::function<void(const std::uint8_t*, std::size_t)>;

const std::map<std::string, Entry>& entries() {
  static const std::map<std::string, Entry> e = {
      {"graph_text", graph_text},   {"graph_overrides", graph_overrides}, {"mcap_file", mcap_file},
      {"cdr_message", cdr_message}, {"live_input", live_input},           {"live_session", live_session}};
  return e;
}

TEST(FuzzRegressions, EveryKeptInputRunsThroughItsEntry) {
  const std::filesystem::path top = std::filesystem::path(COHORT_SOURCE_DIR) / "fuzz" / "regressions";
  std::size_t n = 0;
  for (const auto& [name, entry] : entries()) {
    if (!std::filesystem::is_directory(top / name)) continue;
    for (const auto& f : std::filesystem::directory_iterator(top / name)) {
      std::ifstream in(f.path(), std::ios::binary);
      const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                            std::istreambuf_iterator<char>());
      SCOPED_TRACE(f.path().string());
      entry(bytes.data(), bytes.size());
      ++n;
    }
  }
  std::printf("%zu kept inputs\n", n);
  // Every directory names an entry (a misspelt one would silently hold inputs nobody runs).
  if (!std::filesystem::is_directory(top)) return;
  for (const auto& d : std::filesystem::directory_iterator(top)) {
    if (d.is_directory()) {
      EXPECT_EQ(entries().count(d.path().filename().string()), 1u) << d.path();
    }
  }
}

TEST(FuzzRegressions, EverySeedRunsThroughItsEntry) {
  const auto all = seeds(COHORT_SOURCE_DIR);
  for (const auto& [name, entry] : entries()) {
    ASSERT_EQ(all.count(name), 1u) << name << " has no seeds";
    EXPECT_FALSE(all.at(name).empty()) << name;
    for (const auto& s : all.at(name)) entry(s.data(), s.size());
  }
}

}  // namespace
}  // namespace cohort::fuzz
