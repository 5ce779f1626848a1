// `cohort replay` end to end: counts per channel, the time window, topic filters, pacing, errors.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <regex>

#include "tests/replay/replay_fixture.h"

using namespace cohort::replay_testing;

namespace {

// The count printed for `topic` in a replay summary, or -1.
long long printed_count(const std::string& out, const std::string& topic) {
  std::smatch m;
  const std::regex re("(^|\n)" + std::regex_replace(topic, std::regex("\\."), "\\.") + " +([0-9]+) messages");
  return std::regex_search(out, m, re) ? std::stoll(m[2]) : -1;
}

class Replay : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    file_ = new std::string(scratch("integrator.mcap"));
    counts_ =
        new std::map<std::string, std::uint64_t>(record_graph("graphs/examples/integrator.yaml", *file_));
  }
  static void TearDownTestSuite() {
    std::filesystem::remove(*file_);
    delete file_;
    delete counts_;
  }
  static std::string* file_;
  static std::map<std::string, std::uint64_t>* counts_;
};
std::string* Replay::file_ = nullptr;
std::map<std::string, std::uint64_t>* Replay::counts_ = nullptr;

TEST_F(Replay, DryReplayCountsEveryRecordedMessage) {
  const auto r = run_cohort("replay " + *file_ + " --rate 0");
  ASSERT_EQ(r.code, 0) << r.err;
  std::uint64_t total = 0;
  for (const auto& [topic, n] : *counts_) {
    EXPECT_EQ(printed_count(r.out, topic), static_cast<long long>(n)) << topic << "\n" << r.out;
    total += n;
  }
  // 5 s at 100 Hz with the first step at 0: 501 samples per 100 Hz output, 51 at 10 Hz.
  EXPECT_EQ(counts_->at("position.out"), 501u);
  EXPECT_EQ(counts_->at("scaled.out"), 51u);
  EXPECT_NE(r.out.find("replayed " + std::to_string(total) + " messages"), std::string::npos) << r.out;
}

TEST_F(Replay, WindowAndTopicsSelect) {
  // [1 s, 2 s] inclusive on 100 Hz and 10 Hz channels: 101 and 11 samples.
  const auto r =
      run_cohort("replay " + *file_ + " --rate 0 --start 1 --end 2 --topics 'position.*,scaled.out'");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(printed_count(r.out, "position.out"), 101) << r.out;
  EXPECT_EQ(printed_count(r.out, "scaled.out"), 11) << r.out;
  EXPECT_EQ(printed_count(r.out, "rate.out"), -1) << r.out;
  EXPECT_NE(r.out.find("1.000000 .. 2.000000 s"), std::string::npos) << r.out;
}

TEST_F(Replay, PacedByRecordedTimes) {
  // 0.4 s of recording at rate 2 takes about 0.2 s of wall time.
  const auto r = run_cohort("replay " + *file_ + " --start 1 --end 1.4 --rate 2 --topics scaled.out");
  ASSERT_EQ(r.code, 0) << r.err;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.out, m, std::regex("in ([0-9.]+) s wall"))) << r.out;
  const double wall = std::stod(m[1]);
  EXPECT_GE(wall, 0.19) << r.out;
  EXPECT_LT(wall, 1.0) << r.out;
}

TEST_F(Replay, BadInputIsRefusedClearly) {
  const auto none = run_cohort("replay " + *file_ + " --rate 0 --topics 'nothing.*'");
  EXPECT_EQ(none.code, 2);
  EXPECT_NE(none.err.find("no channel"), std::string::npos) << none.err;
  const auto missing = run_cohort("replay /nonexistent/file.mcap");
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.err.find("error"), std::string::npos) << missing.err;
  const auto neg = run_cohort("replay " + *file_ + " --rate -1");
  EXPECT_EQ(neg.code, 2);
  // Times beyond what nanoseconds in 64 bits hold are refused, not wrapped into other times.
  const auto huge = run_cohort("replay " + *file_ + " --start 1e11");
  EXPECT_EQ(huge.code, 2);
  EXPECT_NE(huge.err.find("cohort replay: error: --start must be between 0 and 1e+09 s (got 1e+11)"),
            std::string::npos)
      << huge.err;
  const auto nan = run_cohort("replay " + *file_ + " --end nan");
  EXPECT_EQ(nan.code, 2) << nan.err;
}

}  // namespace
