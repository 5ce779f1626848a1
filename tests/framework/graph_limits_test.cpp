// The limits that keep a hostile graph file bounded (README "Limits"): each is an error at the
// place that passes it, never a crash, a hang or memory without end.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "framework/graph/loader.h"
#include "framework/graph/raw_graph.h"
#include "tests/framework/test_components.h"

using namespace cohort;

namespace {

/// A fresh directory for the test's files.
std::filesystem::path scratch() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const auto dir = std::filesystem::temp_directory_path() /
                   ("cohort_limits_" + std::to_string(::getpid()) + "_" + info->name());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

void write(const std::filesystem::path& p, const std::string& text) {
  std::ofstream(p) << text;
}

/// Loads `path`; returns its errors, one per line.
std::string errors_of(const std::string& path) {
  const Registry reg = testing_components::make_registry();
  Diagnostics diag;
  EXPECT_FALSE(load_graph(path, reg, {}, diag)) << path << " loaded";
  std::string out;
  for (const auto& d : diag.items()) out += d.str() + "\n";
  return out;
}

TEST(GraphLimits, AnAliasOfAliasesStopsAtTheNodeLimit) {
  // Six lines that would expand to a million nodes.
  const auto dir = scratch();
  write(dir / "bomb.yaml",
        "args:\n"
        "  a: &a [0, 0, 0, 0, 0, 0, 0, 0, 0, 0]\n"
        "  b: &b [*a, *a, *a, *a, *a, *a, *a, *a, *a, *a]\n"
        "  c: &c [*b, *b, *b, *b, *b, *b, *b, *b, *b, *b]\n"
        "  d: &d [*c, *c, *c, *c, *c, *c, *c, *c, *c, *c]\n"
        "  e: &e [*d, *d, *d, *d, *d, *d, *d, *d, *d, *d]\n"
        "  f: [*e, *e, *e, *e, *e, *e, *e, *e, *e, *e]\n"
        "components: []\n");
  const std::string e = errors_of((dir / "bomb.yaml").string());
  EXPECT_NE(e.find((dir / "bomb.yaml").string() + ":"), std::string::npos) << e;
  EXPECT_NE(e.find("the document grows past 100000 nodes here (aliases expanded"), std::string::npos) << e;
}

TEST(GraphLimits, AFileOverTheSizeLimitIsNotParsed) {
  const auto dir = scratch();
  write(dir / "big.yaml", "description: \"" + std::string(kMaxGraphFileBytes, 'x') + "\"\n");
  const std::string e = errors_of((dir / "big.yaml").string());
  EXPECT_NE(e.find("big.yaml:1:1: error: the file holds 1048592 bytes; a graph file is at most 1048576"),
            std::string::npos)
      << e;
}

TEST(GraphLimits, IncludesNestAtMostSixteenDeep) {
  const auto dir = scratch();
  for (std::size_t i = 0; i <= kMaxIncludeDepth; ++i)
    write(dir / ("f" + std::to_string(i) + ".yaml"),
          i == kMaxIncludeDepth ? "components: []\n"
                                : "include:\n  - file: f" + std::to_string(i + 1) + ".yaml\n");
  const std::string e = errors_of((dir / "f0.yaml").string());
  // f15.yaml, the 16th file open, is where the 17th would be included.
  EXPECT_NE(e.find("f15.yaml:2:11: error: including '"), std::string::npos) << e;
  EXPECT_NE(e.find("f16.yaml' here nests includes 17 files deep; at most 16 are allowed"), std::string::npos)
      << e;
}

TEST(GraphLimits, IncludesThatDoubleAtEachLevelStopAtTheReadLimit) {
  // Each file includes the next twice: 2^11 reads of twelve files.
  const auto dir = scratch();
  for (int i = 0; i <= 11; ++i) {
    const std::string next = "f" + std::to_string(i + 1) + ".yaml";
    write(dir / ("f" + std::to_string(i) + ".yaml"),
          i == 11 ? "components: []\n" : "include:\n  - file: " + next + "\n  - file: " + next + "\n");
  }
  const std::string e = errors_of((dir / "f0.yaml").string());
  EXPECT_NE(e.find("reads a graph file for the 1001th time (includes and repeats counted); at most 1000"),
            std::string::npos)
      << e;
  EXPECT_EQ(e.find("\n"), e.size() - 1) << "reported once: " << e;
}

}  // namespace
