// merge_recordings: several MCAP files into one (framework/record/mcap_merge.h).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "framework/record/mcap_merge.h"
#include "framework/record/run_metadata.h"
#include "tests/record/record_fixture.h"

namespace cohort::record::testing {
namespace {

/// A file with channels `topics` (schema "cohort::msgs::Scalar" unless `schema`) and one message
/// per (topic index, log time) given, whose single byte is the time in ms; "cohort.run"
/// metadata naming `process`.
void write_input(const std::string& path, const std::vector<std::string>& topics,
                 const std::vector<std::pair<std::size_t, std::uint64_t>>& messages,
                 const std::string& process, const std::string& schema = "cohort::msgs::Scalar") {
  McapWriter w(path);
  const std::uint16_t s = w.add_schema(schema, "omgidl", "struct X { double value; };");
  std::vector<std::uint16_t> ids;
  for (const std::string& t : topics) ids.push_back(w.add_channel(s, t, "cdr"));
  Metadata run = run_metadata("team.yaml", "components: []", 7);
  run.entries["process"] = process;
  w.add_metadata(run);
  for (const auto& [k, t] : messages) {
    const std::uint8_t b = static_cast<std::uint8_t>(t / 1000000);
    w.write(ids[k], t, t, &b, 1);
  }
  w.finish();
}

struct Read {
  std::vector<std::string> topic;  // per message, in file order
  std::vector<std::uint64_t> time;
  std::vector<std::uint8_t> byte;
};

Read read_all(McapReader& r) {
  Read out;
  auto c = r.messages();
  while (const Message* m = c.next()) {
    out.topic.push_back(r.channels().at(m->channel_id).topic);
    out.time.push_back(m->log_time);
    out.byte.push_back(m->data[0]);
  }
  return out;
}

constexpr std::uint64_t kMs = 1000000;

TEST(Merge, MessagesOfEveryInputComeOutInLogTimeOrderOnOneChannelPerTopic) {
  ScratchDir dir;
  write_input(dir.file("a.mcap"), {"plant.states", "shared.x"}, {{0, 10 * kMs}, {1, 20 * kMs}, {0, 30 * kMs}},
              "plant");
  write_input(dir.file("b.mcap"), {"robot.cmd", "shared.x"}, {{0, 10 * kMs}, {1, 25 * kMs}}, "robot_1");
  const MergeSummary s = merge_recordings({dir.file("a.mcap"), dir.file("b.mcap")}, dir.file("m.mcap"));
  EXPECT_EQ(s.messages, 5u);
  EXPECT_EQ(s.channels, 3u);
  EXPECT_TRUE(s.warnings.empty());

  McapReader r;
  ASSERT_TRUE(r.open(dir.file("m.mcap"))) << r.error();
  EXPECT_TRUE(r.issues().empty());
  EXPECT_EQ(r.schemas().size(), 1u);  // the same schema once
  const Read m = read_all(r);
  // Equal times: the first input's message first.
  EXPECT_EQ(m.topic,
            (std::vector<std::string>{"plant.states", "robot.cmd", "shared.x", "shared.x", "plant.states"}));
  EXPECT_EQ(m.byte, (std::vector<std::uint8_t>{10, 10, 20, 25, 30}));
  // The run's metadata once, without the process it was recorded in.
  const Metadata* run = r.find_metadata(kRunMetadataName);
  ASSERT_NE(run, nullptr);
  EXPECT_EQ(run->entries.count("process"), 0u);
  EXPECT_EQ(run->entries.at("seed"), "7");
  EXPECT_EQ(r.metadata().size(), 1u);
}

TEST(Merge, ATopicWithAnotherSchemaInAnotherInputIsAnErrorNamingBoth) {
  ScratchDir dir;
  write_input(dir.file("a.mcap"), {"x.out"}, {{0, kMs}}, "a");
  write_input(dir.file("b.mcap"), {"x.out"}, {{0, kMs}}, "b", "cohort::msgs::Pose2");
  try {
    merge_recordings({dir.file("a.mcap"), dir.file("b.mcap")}, dir.file("m.mcap"));
    FAIL() << "merged";
  } catch (const RecordError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(dir.file("b.mcap") + ": channel x.out has schema 'cohort::msgs::Pose2'"),
              std::string::npos)
        << what;
    EXPECT_NE(what.find("but in " + dir.file("a.mcap") + " 'cohort::msgs::Scalar'"), std::string::npos)
        << what;
  }
}

TEST(Merge, ATruncatedInputGivesItsCompleteMessagesAndAWarning) {
  ScratchDir dir;
  std::vector<std::pair<std::size_t, std::uint64_t>> many;
  for (std::uint64_t t = 1; t <= 200; ++t) many.push_back({0, t * 100 * kMs});  // 1 s chunks: 20 of them
  write_input(dir.file("a.mcap"), {"x.out"}, many, "a");
  std::vector<std::uint8_t> bytes = read_bytes(dir.file("a.mcap"));
  bytes.resize(bytes.size() * 2 / 3);
  write_bytes(dir.file("cut.mcap"), bytes);
  write_input(dir.file("b.mcap"), {"y.out"}, {{0, kMs}}, "b");

  const MergeSummary s = merge_recordings({dir.file("cut.mcap"), dir.file("b.mcap")}, dir.file("m.mcap"));
  ASSERT_FALSE(s.warnings.empty());
  EXPECT_EQ(s.warnings[0].rfind(dir.file("cut.mcap") + ": ", 0), 0u) << s.warnings[0];
  McapReader cut;
  ASSERT_TRUE(cut.open(dir.file("cut.mcap")));
  const std::size_t intact = read_all(cut).time.size();
  EXPECT_GT(intact, 50u);
  EXPECT_EQ(s.messages, intact + 1);
}

TEST(Merge, TheOutputCannotBeOneOfTheInputsAndAMissingInputIsNamed) {
  ScratchDir dir;
  write_input(dir.file("a.mcap"), {"x.out"}, {{0, kMs}}, "a");
  EXPECT_THROW(merge_recordings({dir.file("a.mcap")}, dir.file("a.mcap")), RecordError);
  McapReader still;
  EXPECT_TRUE(still.open(dir.file("a.mcap"))) << "the input was overwritten";
  try {
    merge_recordings({dir.file("a.mcap"), dir.file("none.mcap")}, dir.file("m.mcap"));
    FAIL() << "merged";
  } catch (const RecordError& e) {
    EXPECT_NE(std::string(e.what()).find(dir.file("none.mcap")), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace cohort::record::testing
