// ReplaySource: recorded samples reach the inlets at their stamps, the latest at or before the
// tick, within the chosen window. Where a consumer sees them within a tick is the executor's rule
// (tests/framework/external_test.cpp).
#include <gtest/gtest.h>

#include "framework/record/replay_source.h"
#include "framework/record/run_metadata.h"
#include "framework/record/run_recording.h"
#include "tests/record/record_fixture.h"

using namespace cohort;
using namespace cohort::record;
using namespace cohort::record::testing;

namespace {

// 10 samples of a robot state at 0, 10, .. 90 ms, the k-th with pose.x = k / 2.
std::string make_recording(const ScratchDir& dir, bool with_run_metadata) {
  const std::string path = dir.file("states.mcap");
  Metadata meta = run_metadata("g.yaml", "", 1);
  if (!with_run_metadata) meta.name = "other";
  RunRecording rec(path, meta, false);
  TypedSlot<msgs::RobotState> slot(msg_type<msgs::RobotState>());
  const Topic topic{"plant.state", 0, 0, 0, slot.type, &slot};
  rec.on_subscribe(topic);
  for (int k = 0; k < 10; ++k) {
    slot.value = robot_state(k);
    slot.stamp_ns = 10'000'000ll * k + (with_run_metadata ? 0 : 5'000'000'000ll);
    rec.on_sample(topic, slot);
  }
  EXPECT_TRUE(rec.finish(stderr, true));
  return path;
}

// Which sample a slot holds.
int id_in(const Slot* s) {
  return static_cast<int>(2 * static_cast<const msgs::RobotState*>(s->data)->pose.x);
}

}  // namespace

// An inlet of the executor's, as a source sees it: a staging slot.
struct TestInlet {
  TypedSlot<msgs::RobotState> slot{msg_type<msgs::RobotState>()};
  Inlet inlet{"plant.state", &slot};
};

TEST(ReplaySource, StagesEachMessageAtItsStamp) {
  ScratchDir dir;
  McapReader reader;
  ASSERT_TRUE(reader.open(make_recording(dir, true)));
  EXPECT_EQ(time_origin(reader), 0u);  // a cohort run: its own clock
  ReplaySource src(reader, 0);
  TestInlet in;
  ASSERT_TRUE(src.feed(in.inlet));
  Inlet missing{"plant.nothing", &in.slot};
  EXPECT_FALSE(src.feed(missing));
  src.start(0, 1'000'000'000);
  ASSERT_TRUE(src.next_ns());
  EXPECT_EQ(*src.next_ns(), 0);
  src.advance_to(0);
  EXPECT_EQ(in.slot.seq, 1u);
  EXPECT_EQ(id_in(&in.slot), 0);
  src.advance_to(5'000'000);  // between samples: still the one of 0 ms
  EXPECT_EQ(in.slot.seq, 1u);
  EXPECT_EQ(in.slot.stamp_ns, 0);
  src.advance_to(10'000'000);
  EXPECT_EQ(id_in(&in.slot), 1);
  EXPECT_EQ(in.slot.stamp_ns, 10'000'000);
  src.advance_to(45'000'000);  // several samples in one step: the latest wins
  EXPECT_EQ(id_in(&in.slot), 4);
  EXPECT_EQ(in.slot.seq, 5u);
  src.advance_to(2'000'000'000);
  EXPECT_EQ(id_in(&in.slot), 9);
  EXPECT_EQ(src.fed().at(0).injected, 10u);
  EXPECT_FALSE(src.next_ns());
}

TEST(ReplaySource, WindowAndOriginOfAForeignRecording) {
  ScratchDir dir;
  McapReader reader;
  ASSERT_TRUE(reader.open(make_recording(dir, false)));
  // Not a cohort run: graph time 0 is the first message (logged at 5 s).
  EXPECT_EQ(time_origin(reader), 5'000'000'000u);
  ReplaySource src(reader, time_origin(reader));
  TestInlet in;
  ASSERT_TRUE(src.feed(in.inlet));
  src.start(25'000'000, 60'000'000);  // samples 3 .. 6 (30 .. 60 ms), after sample 2 held from the start
  ASSERT_TRUE(src.next_ns());
  EXPECT_EQ(*src.next_ns(), 30'000'000);
  src.advance_to(1'000'000'000);
  EXPECT_EQ(id_in(&in.slot), 6);
  EXPECT_EQ(in.slot.stamp_ns, 60'000'000);
  EXPECT_EQ(src.fed().at(0).injected, 5u);
}

// From --start on, each channel holds its latest message before the start from the first tick, as
// a live input would (a channel published once a second must not go missing for up to a second).
TEST(ReplaySource, StartsHoldingEachChannelsLatestMessageBeforeTheStart) {
  ScratchDir dir;
  McapReader reader;
  ASSERT_TRUE(reader.open(make_recording(dir, true)));
  ReplaySource src(reader, 0);
  TestInlet in;
  ASSERT_TRUE(src.feed(in.inlet));
  src.start(45'000'000, 1'000'000'000);
  EXPECT_EQ(id_in(&in.slot), 4);  // logged at 40 ms
  EXPECT_EQ(in.slot.stamp_ns, 40'000'000);
  ASSERT_TRUE(src.next_ns());
  EXPECT_EQ(*src.next_ns(), 50'000'000);  // the window itself starts after the start
  src.advance_to(50'000'000);
  EXPECT_EQ(id_in(&in.slot), 5);
  EXPECT_EQ(src.fed()[0].injected, 2u);

  src.start(0, -1);  // an empty window replays nothing
  EXPECT_FALSE(src.next_ns());
}
