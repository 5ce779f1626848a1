// The pieces `cohort run --record` uses: topic patterns and the end-of-run report.
#include <gtest/gtest.h>

#include "framework/record/run_metadata.h"
#include "framework/record/run_recording.h"
#include "tests/record/record_fixture.h"

using namespace cohort;
using namespace cohort::record;
using namespace cohort::record::testing;

namespace {
std::string read_all_text(std::FILE* f) {
  std::rewind(f);
  std::string s;
  char buf[512];
  while (std::fgets(buf, sizeof buf, f)) s += buf;
  return s;
}
}  // namespace

TEST(TopicFilter, MatchesCommaSeparatedGlobs) {
  const TopicFilter all;
  EXPECT_TRUE(all.matches("plant.states"));
  const TopicFilter f("plant.*, vision_?.observation ,mode_switch_1.mode");
  EXPECT_EQ(f.patterns().size(), 3u);
  EXPECT_TRUE(f.matches("plant.states"));
  EXPECT_TRUE(f.matches("vision_2.observation"));
  EXPECT_FALSE(f.matches("vision_12.observation"));
  EXPECT_TRUE(f.matches("mode_switch_1.mode"));
  EXPECT_FALSE(f.matches("mode_switch_2.mode"));
  EXPECT_FALSE(f.matches("estimator_1.target"));
  EXPECT_TRUE(TopicFilter(",,").patterns().empty());
}

TEST(RunRecording, RecordsWithTheRunMetadataAndReportsAtTheEnd) {
  ScratchDir dir;
  const std::string path = dir.file("run.mcap");
  {
    RunRecording rec(path, run_metadata("graphs/demo.yaml", "clock: {}\n", 4, {{"a.b", "1"}}), false);
    TypedSlot<msgs::RobotState> slot(msg_type<msgs::RobotState>());
    const Topic topic{"plant.states", 3, 0, 0, slot.type, &slot};  // any index: the sink's own key
    rec.on_subscribe(topic);
    for (int i = 0; i < 100; ++i) {
      slot.value = robot_state(i);
      slot.stamp_ns = 1'000'000ll * i;
      rec.on_sample(topic, slot);
    }
    std::FILE* err = std::tmpfile();
    ASSERT_TRUE(rec.finish(err, false));
    const std::string text = read_all_text(err);
    std::fclose(err);
    EXPECT_NE(text.find("recorded 100 messages on 1 channels to " + path), std::string::npos) << text;
    EXPECT_EQ(text.find("warning"), std::string::npos) << text;
  }
  McapReader r;
  ASSERT_TRUE(r.open(path)) << r.error();
  const Metadata* m = r.find_metadata(kRunMetadataName);
  ASSERT_NE(m, nullptr);
  EXPECT_EQ(m->entries.at("graph_path"), "graphs/demo.yaml");
  EXPECT_EQ(run_overrides(*m).at("a.b"), "1");
  const auto got = read_all(r);
  ASSERT_EQ(got.size(), 100u);
  msgs::RobotState s;
  ASSERT_TRUE(decode_cdr(got[42].bytes.data(), got[42].bytes.size(), s));
  EXPECT_EQ(s, robot_state(42));
  EXPECT_EQ(got[42].log_time, 42'000'000u);
}
