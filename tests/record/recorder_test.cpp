// The background recorder: everything pushed is written or counted as dropped, never both.
#include <gtest/gtest.h>

#include <thread>

#include "framework/record/recorder.h"
#include "framework/record/run_metadata.h"
#include "tests/record/record_fixture.h"

using namespace cohort;
using namespace cohort::record;
using namespace cohort::record::testing;

namespace {

const msgs::RobotState* as_state(const std::vector<std::uint8_t>& bytes, msgs::RobotState& out) {
  return decode_cdr(bytes.data(), bytes.size(), out) ? &out : nullptr;
}

class RecorderModes : public ::testing::TestWithParam<EncodeIn> {};

}  // namespace

TEST_P(RecorderModes, WritesEveryMessageWhenTheQueueKeepsUp) {
  ScratchDir dir;
  const std::string path = dir.file("rec.mcap");
  RecorderOptions o;
  o.encode_in = GetParam();
  o.metadata.push_back(run_metadata("g.yaml", "components: []\n", 9));
  Recorder rec(path, o);
  const auto a = rec.add_channel("/robot1/state", msg_type<msgs::RobotState>());
  const auto b = rec.add_channel("/team/states", msg_type<msgs::TeamStates>());
  for (int i = 0; i < 5000; ++i) {
    const msgs::RobotState s = robot_state(i);
    ASSERT_TRUE(rec.push(a, 1'000'000ll * i, &s));
    if (i % 10 == 0) {
      const msgs::TeamStates t = team_states(i);
      ASSERT_TRUE(rec.push(b, 1'000'000ll * i, &t));
    }
  }
  rec.add_metadata({"late", {{"k", "v"}}});
  const RecordSummary sum = rec.finish();
  EXPECT_TRUE(sum.ok()) << sum.error;
  EXPECT_EQ(sum.written, 5500u);
  EXPECT_EQ(sum.dropped, 0u);
  ASSERT_EQ(sum.channels.size(), 2u);
  EXPECT_EQ(sum.channels[0].topic, "/robot1/state");
  EXPECT_EQ(sum.channels[0].written, 5000u);
  EXPECT_EQ(sum.channels[1].written, 500u);
  EXPECT_GT(sum.bytes, 0u);
  // finish() is idempotent and push() after it is refused.
  EXPECT_EQ(rec.finish().written, 5500u);
  const msgs::RobotState s0 = robot_state(0);
  EXPECT_FALSE(rec.push(a, 0, &s0));

  McapReader r;
  ASSERT_TRUE(r.open(path)) << r.error();
  EXPECT_TRUE(r.indexed());
  EXPECT_TRUE(r.issues().empty()) << r.issues_text();
  EXPECT_EQ(r.chunk_indexes().front().compression, "lz4");
  EXPECT_NE(r.find_metadata(kRunMetadataName), nullptr);
  EXPECT_NE(r.find_metadata("late"), nullptr);
  ReadOptions only_a;
  only_a.channels = {r.find_channel("/robot1/state")->id};
  const auto got = read_all(r, only_a);
  ASSERT_EQ(got.size(), 5000u);
  for (int i = 0; i < 5000; i += 499) {
    msgs::RobotState s;
    ASSERT_NE(as_state(got[i].bytes, s), nullptr);
    EXPECT_EQ(s, robot_state(i));
    EXPECT_EQ(got[i].log_time, 1'000'000ull * i);
    EXPECT_EQ(got[i].sequence, static_cast<std::uint32_t>(i));
  }
  msgs::TeamStates t;
  const auto team = read_all(r, ReadOptions{0, ~0ull, {r.find_channel("/team/states")->id}});
  ASSERT_EQ(team.size(), 500u);
  ASSERT_TRUE(decode_cdr(team[7].bytes.data(), team[7].bytes.size(), t));
  EXPECT_EQ(t.robots.size(), team_states(70).robots.size());
}

INSTANTIATE_TEST_SUITE_P(BothEncodings, RecorderModes, ::testing::Values(EncodeIn::Writer, EncodeIn::Caller),
                         [](const auto& info) {
                           return std::string(info.param == EncodeIn::Writer ? "writer" : "caller");
                         });

TEST(Recorder, AFullQueueDropsAndCountsInsteadOfBlocking) {
  ScratchDir dir;
  const std::string path = dir.file("drops.mcap");
  RecorderOptions o;
  o.queue_bytes = 64 * 1024;  // about 60 TeamStates structs
  Recorder rec(path, o);
  const auto id = rec.add_channel("/team/states", msg_type<msgs::TeamStates>());
  const msgs::TeamStates t = team_states(4);
  std::uint64_t accepted = 0;
  const int pushed = 200000;
  for (int i = 0; i < pushed; ++i) accepted += rec.push(id, i, &t) ? 1 : 0;
  const RecordSummary sum = rec.finish();
  EXPECT_GT(sum.dropped, 0u) << "200000 pushes into a 64 KiB queue without pause must overflow it";
  EXPECT_EQ(sum.written, accepted);
  EXPECT_EQ(sum.written + sum.dropped, static_cast<std::uint64_t>(pushed));
  EXPECT_EQ(sum.channels[0].dropped, sum.dropped);

  McapReader r;
  ASSERT_TRUE(r.open(path)) << r.error();
  const auto got = read_all(r);
  EXPECT_EQ(got.size(), sum.written);
  for (std::size_t k = 1; k < got.size(); ++k) ASSERT_LT(got[k - 1].log_time, got[k].log_time);
}

TEST(Recorder, RefusesUnknownChannelsAndAcceptsChannelsAddedLate) {
  ScratchDir dir;
  const std::string path = dir.file("late.mcap");
  Recorder rec(path);
  const msgs::RobotState s = robot_state(1);
  EXPECT_FALSE(rec.push(0, 0, &s));
  EXPECT_FALSE(rec.push(3, 0, &s));
  const auto a = rec.add_channel("/a", msg_type<msgs::RobotState>());
  for (int i = 0; i < 100; ++i) rec.push(a, i, &s);
  const auto b = rec.add_channel("/b", msg_type<msgs::RobotState>());  // after pushes began
  for (int i = 100; i < 200; ++i) rec.push(b, i, &s);
  const RecordSummary sum = rec.finish();
  EXPECT_EQ(sum.written, 200u);
  McapReader r;
  ASSERT_TRUE(r.open(path)) << r.error();
  EXPECT_EQ(r.statistics().channel_message_counts.at(r.find_channel("/b")->id), 100u);
}

TEST(Recorder, SeveralProducerThreadsKeepEachChannelInOrder) {
  ScratchDir dir;
  const std::string path = dir.file("threads.mcap");
  Recorder rec(path);
  constexpr int kThreads = 3, kEach = 20000;
  std::vector<std::uint16_t> ids;
  for (int k = 0; k < kThreads; ++k)
    ids.push_back(rec.add_channel("/robot" + std::to_string(k) + "/state", msg_type<msgs::RobotState>()));
  std::vector<std::thread> threads;
  for (int k = 0; k < kThreads; ++k)
    threads.emplace_back([&, k] {
      for (int i = 0; i < kEach; ++i) {
        const msgs::RobotState s = robot_state(i);
        rec.push(ids[k], 1000ll * i + k, &s);
      }
    });
  for (auto& t : threads) t.join();
  const RecordSummary sum = rec.finish();
  EXPECT_EQ(sum.written + sum.dropped, static_cast<std::uint64_t>(kThreads * kEach));
  EXPECT_EQ(sum.dropped, 0u) << "the default queue holds all of it";
  McapReader r;
  ASSERT_TRUE(r.open(path)) << r.error();
  for (int k = 0; k < kThreads; ++k) {
    const auto got =
        read_all(r, ReadOptions{0, ~0ull, {r.find_channel("/robot" + std::to_string(k) + "/state")->id}});
    ASSERT_EQ(got.size(), static_cast<std::size_t>(kEach));
    for (int i = 0; i < kEach; i += 997) {
      msgs::RobotState s;
      ASSERT_NE(as_state(got[i].bytes, s), nullptr);
      EXPECT_EQ(s, robot_state(i));
    }
  }
}

TEST(Recorder, AnOldChunkReachesTheFileWhileRecordingContinues) {
  // If the process dies now, the file still holds what was pushed a moment ago.
  ScratchDir dir;
  const std::string path = dir.file("live.mcap");
  RecorderOptions o;
  o.max_chunk_age_s = 0.02;
  Recorder rec(path, o);
  const auto id = rec.add_channel("/robot1/state", msg_type<msgs::RobotState>());
  for (int i = 0; i < 10; ++i) {
    const msgs::RobotState s = robot_state(i);
    rec.push(id, i, &s);
  }
  std::size_t seen = 0;
  for (int wait = 0; wait < 200 && seen < 10; ++wait) {  // up to 2 s on a loaded machine
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    McapReader r;
    if (r.open(path)) seen = read_all(r).size();
  }
  EXPECT_EQ(seen, 10u);
  rec.finish();
}

TEST(Recorder, TheSameMessagesGiveAByteIdenticalFile) {
  // What makes simulated runs reproducible: nothing in the file depends on wall time or on
  // how the threads were scheduled.
  ScratchDir dir;
  auto record = [&](const std::string& name) {
    RecorderOptions o;
    o.writer.chunk_size = 4096;
    o.metadata.push_back(run_metadata("g.yaml", "components: []\n", 5));
    Recorder rec(dir.file(name), o);
    const auto a = rec.add_channel("/robot1/state", msg_type<msgs::RobotState>());
    const auto b = rec.add_channel("/team/states", msg_type<msgs::TeamStates>());
    for (int i = 0; i < 3000; ++i) {
      const msgs::RobotState s = robot_state(i);
      rec.push(a, 1'000'000ll * i, &s);
      if (i % 7 == 0) std::this_thread::yield();  // vary the interleaving with the writer thread
      const msgs::TeamStates t = team_states(i);
      rec.push(b, 1'000'000ll * i, &t);
    }
    EXPECT_EQ(rec.finish().dropped, 0u);
    return read_bytes(dir.file(name));
  };
  const auto first = record("first.mcap");
  const auto second = record("second.mcap");
  ASSERT_GT(first.size(), 10000u);
  EXPECT_TRUE(first == second) << "recordings of the same messages differ";
}

TEST(Recorder, AnUnwritablePathThrowsAtOnce) {
  ScratchDir dir;
  EXPECT_THROW(Recorder(dir.file("missing/dir/x.mcap")), RecordError);
}

// Channels added while the writer thread runs: it looks each new channel up as soon as it hears
// of it, so the channel must be there by then. A stress of that interleaving: the writer once
// heard of a channel before it was published and met a null slot (UBSan saw it, rarely, in the
// sanitizer suite; the window is a few instructions wide).
TEST(Recorder, ChannelsAddedWhileTheWriterRunsAreAllWritten) {
  ScratchDir dir;
  const std::string path = dir.file("many.mcap");
  Recorder rec(path, {});
  const int n = 4000;
  for (int i = 0; i < n; ++i) {
    const auto id = rec.add_channel("/c" + std::to_string(i), msg_type<msgs::RobotState>());
    const msgs::RobotState s = robot_state(i);
    ASSERT_TRUE(rec.push(id, i, &s));
    if (i % 16 == 0) std::this_thread::yield();  // lets the writer thread in between adds
  }
  const RecordSummary sum = rec.finish();
  EXPECT_TRUE(sum.ok()) << sum.error;
  EXPECT_EQ(sum.written, static_cast<std::uint64_t>(n));
  EXPECT_EQ(sum.dropped, 0u);
  McapReader r;
  ASSERT_TRUE(r.open(path)) << r.error();
  EXPECT_EQ(r.channels().size(), static_cast<std::size_t>(n));
}
