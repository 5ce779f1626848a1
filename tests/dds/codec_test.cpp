// framework/dds without a network: the sertype's encode/decode of cohort messages, what its
// receive path refuses, topic names, the IDL for idlc and its hash.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <vector>

#include "components/msgs/mode.h"
#include "components/msgs/robot.h"
#include "components/msgs/scalar.h"
#include "framework/dds/idl.h"
#include "framework/dds/sertype.h"
#include "framework/dds/topic_name.h"
#include "framework/dds/writer_presence.h"

namespace cohort::dds {
namespace {

/// A sertype owned by the test (no topic uses it), freed at the end of the scope.
struct TestSertype {
  ddsi_sertype* t;
  TestSertype(const MsgType* msg, const char* topic) : t(new_sertype(msg->name, msg, topic)) {}
  ~TestSertype() { ddsi_sertype_free(t); }
};

/// The wire bytes Cyclone would send for `msg` (through from_sample and to_ser).
template <class T>
std::vector<std::uint8_t> wire_bytes(const TestSertype& st, const T& msg) {
  ddsi_serdata* d = ddsi_serdata_from_sample(st.t, SDK_DATA, &msg);
  std::vector<std::uint8_t> bytes(ddsi_serdata_size(d));
  ddsi_serdata_to_ser(d, 0, bytes.size(), bytes.data());
  ddsi_serdata_unref(d);
  return bytes;
}

/// A serdata as Cyclone's receive path builds it from wire bytes, or null when refused.
ddsi_serdata* received(const TestSertype& st, std::vector<std::uint8_t> bytes) {
  ddsrt_iovec_t iov;
  iov.iov_base = bytes.data();
  iov.iov_len = static_cast<ddsrt_iov_len_t>(bytes.size());
  return ddsi_serdata_from_ser_iov(st.t, SDK_DATA, 1, &iov, bytes.size());
}

/// msg through the sertype: encoded, sent, received and decoded.
template <class T>
T round_trip(const T& msg) {
  const TestSertype st(msg_type<T>(), "cohort/test/round_trip");
  ddsi_serdata* d = received(st, wire_bytes(st, msg));
  EXPECT_NE(d, nullptr);
  T out{};
  if (d) {
    EXPECT_TRUE(ddsi_serdata_to_sample(d, &out, nullptr, nullptr));
    ddsi_serdata_unref(d);
  }
  return out;
}

TEST(DdsSertype, ScalarRoundTrips) {
  EXPECT_EQ(round_trip(msgs::Scalar{-1.25}).value, -1.25);
}

TEST(DdsSertype, ModeSwitchRoundTripsEveryField) {
  msgs::ModeSwitch m;
  m.robot_id = 3;
  m.time = 12.5;
  m.from = msgs::FormationMode::Track;
  m.to = msgs::FormationMode::Follow;
  m.leader_id = 2;
  m.reason = "leader silent";
  const msgs::ModeSwitch r = round_trip(m);
  EXPECT_EQ(r.robot_id, 3);
  EXPECT_EQ(r.time, 12.5);
  EXPECT_EQ(r.from, msgs::FormationMode::Track);
  EXPECT_EQ(r.to, msgs::FormationMode::Follow);
  EXPECT_EQ(r.leader_id, 2);
  EXPECT_EQ(r.reason.str(), "leader silent");
}

TEST(DdsSertype, TeamStatesWithABoundedSequenceRoundTripsEveryField) {
  msgs::TeamStates team;
  for (int i = 1; i <= 3; ++i) {
    msgs::RobotState s;
    s.id = i;
    s.pose = {1.0 * i, -2.0 * i, 0.1 * i};
    s.velocity = {0.5 * i, 0.25 * i, -0.125 * i};
    s.stamp = 10.0 + i;
    team.robots.push_back(s);
  }
  const msgs::TeamStates r = round_trip(team);
  ASSERT_EQ(r.robots.size(), 3u);
  for (int i = 1; i <= 3; ++i) {
    const msgs::RobotState& s = r.robots[i - 1];
    EXPECT_EQ(s.id, i);
    EXPECT_EQ(s.pose.x, 1.0 * i);
    EXPECT_EQ(s.pose.y, -2.0 * i);
    EXPECT_EQ(s.pose.theta, 0.1 * i);
    EXPECT_EQ(s.velocity.vx, 0.5 * i);
    EXPECT_EQ(s.velocity.vy, 0.25 * i);
    EXPECT_EQ(s.velocity.w, -0.125 * i);
    EXPECT_EQ(s.stamp, 10.0 + i);
  }
}

TEST(DdsSertype, WireBytesAreCohortsCdrPaddedToFourWithThePaddingInTheHeader) {
  msgs::ModeSwitch m;
  m.reason = "leader silent";  // a 4-byte header and a 46-byte body: 2 bytes of padding
  std::vector<std::uint8_t> cdr;
  encode_cdr(m, cdr);
  const TestSertype st(msg_type<msgs::ModeSwitch>(), "cohort/test/padding");
  const std::vector<std::uint8_t> wire = wire_bytes(st, m);
  ASSERT_EQ(cdr.size() % 4, 2u);
  ASSERT_EQ(wire.size(), cdr.size() + 2);
  EXPECT_EQ(wire[0], 0x00);
  EXPECT_EQ(wire[1], 0x01);   // CDR_LE
  EXPECT_EQ(wire[3] & 3, 2);  // two bytes of padding
  EXPECT_TRUE(std::equal(cdr.begin() + 4, cdr.end(), wire.begin() + 4));
  EXPECT_EQ(wire[wire.size() - 1], 0);
  EXPECT_EQ(wire[wire.size() - 2], 0);
}

TEST(DdsSertype, OtherEncapsulationsAreRefusedAndCounted) {
  const TestSertype st(msg_type<msgs::Scalar>(), "cohort/test/refused");
  const std::vector<std::uint8_t> body = {0, 0, 0, 0, 0, 0, 0xf0, 0x3f};
  auto with_header = [&](std::uint8_t a, std::uint8_t b) {
    std::vector<std::uint8_t> v(4 + body.size(), 0);
    v[0] = a;
    v[1] = b;
    std::copy(body.begin(), body.end(), v.begin() + 4);
    return v;
  };
  EXPECT_EQ(received(st, with_header(0x00, 0x00)), nullptr);  // CDR_BE
  EXPECT_EQ(received(st, with_header(0x00, 0x07)), nullptr);  // XCDR2 little endian
  EXPECT_EQ(received(st, with_header(0x00, 0x03)), nullptr);  // PL_CDR_LE
  EXPECT_EQ(received(st, {0x00, 0x01}), nullptr);             // shorter than the header
  EXPECT_EQ(refused_samples(st.t), 4u);
  ddsi_serdata* good = received(st, with_header(0x00, 0x01));
  ASSERT_NE(good, nullptr);
  msgs::Scalar s;
  EXPECT_TRUE(ddsi_serdata_to_sample(good, &s, nullptr, nullptr));
  EXPECT_EQ(s.value, 1.0);
  ddsi_serdata_unref(good);
  EXPECT_EQ(refused_samples(st.t), 4u);
}

TEST(DdsSertype, ATruncatedBodyPassesTheHeaderCheckButDoesNotDecode) {
  const TestSertype st(msg_type<msgs::Scalar>(), "cohort/test/truncated");
  ddsi_serdata* d = received(st, {0x00, 0x01, 0x00, 0x00, 0x01, 0x02});
  ASSERT_NE(d, nullptr);
  const SerializedView v = serdata_bytes(d);
  EXPECT_EQ(v.size, 6u);
  msgs::Scalar s;
  EXPECT_FALSE(msg_type<msgs::Scalar>()->decode_cdr(v.data, v.size, &s));
  ddsi_serdata_unref(d);
}

TEST(DdsTopicName, ComponentAndPortUnderCohort) {
  EXPECT_EQ(dds_topic_name("plant.states"), "cohort/plant/states");
  EXPECT_EQ(dds_topic_name("nmpfc_1.cmd"), "cohort/nmpfc_1/cmd");
  EXPECT_EQ(dds_topic_name("robot-1.pose"), "cohort/robot/1/pose");
  EXPECT_NE(dds_topic_name("a-b.c"), dds_topic_name("a.b_c"));
  EXPECT_THROW(dds_topic_name("plant"), std::invalid_argument);
  EXPECT_THROW(dds_topic_name("plant.st-ates"), std::invalid_argument);
  EXPECT_THROW(dds_topic_name("pl ant.states"), std::invalid_argument);
}

TEST(DdsTopicName, BackFromTheTopicToTheChannel) {
  for (const char* channel : {"plant.states", "nmpfc_1.cmd", "robot-1.pose", "a-b-c.d_e"})
    EXPECT_EQ(channel_of_dds_topic(dds_topic_name(channel)), std::optional<std::string>(channel));
  for (const char* other : {"cohort/run", "cohort/", "cohort//x", "cohort/a//b", "cohort/a/", "chatter",
                            "rt/cohort/a/b", "cohort/a b/c", "cohort/a/b-c"})
    EXPECT_EQ(channel_of_dds_topic(other), std::nullopt) << other;
}

TEST(DdsIdl, EachStructOnceAndFinal) {
  const std::string idl = dds_idl({msg_type<msgs::TeamStates>(), msg_type<msgs::RobotState>()});
  EXPECT_NE(idl.find("@final struct RobotState {"), std::string::npos);
  EXPECT_NE(idl.find("@final struct TeamStates {"), std::string::npos);
  EXPECT_NE(idl.find("sequence<cohort::msgs::RobotState, 16> robots;"), std::string::npos);
  std::size_t count = 0;
  for (std::size_t at = idl.find("struct Pose2 {"); at != std::string::npos;
       at = idl.find("struct Pose2 {", at + 1))
    ++count;
  EXPECT_EQ(count, 1u);
  EXPECT_LT(idl.find("struct Pose2"), idl.find("struct RobotState"));  // dependencies first
}

TEST(DdsIdl, HashTellsStructsApartAndTravelsAsUserData) {
  const std::uint64_t scalar = idl_hash(*msg_type<msgs::Scalar>());
  EXPECT_EQ(scalar, idl_hash(*msg_type<msgs::Scalar>()));
  EXPECT_NE(scalar, idl_hash(*msg_type<msgs::Mode>()));
  const std::string ud = idl_user_data(scalar);
  EXPECT_EQ(parse_idl_user_data(ud.data(), ud.size()), scalar);
  EXPECT_EQ(parse_idl_user_data("cohort.idl=12", 13), std::nullopt);
  EXPECT_EQ(parse_idl_user_data("something else entirely..", 26), std::nullopt);
  EXPECT_EQ(parse_idl_user_data(nullptr, 0), std::nullopt);
  EXPECT_EQ(parse_process_user_data(ud.data(), ud.size()), "");
  const std::string named = idl_user_data(scalar, "robot_2");
  EXPECT_EQ(parse_idl_user_data(named.data(), named.size()), scalar);
  EXPECT_EQ(parse_process_user_data(named.data(), named.size()), "robot_2");
  const std::string other = ud + ";owner=x";
  EXPECT_EQ(parse_idl_user_data(other.data(), other.size()), std::nullopt);
  EXPECT_EQ(parse_process_user_data(other.data(), other.size()), "");
}

TEST(WriterPresence, AProcessIsGoneWhenItsLastWriterLosesLivelinessAndBackWhenOneIsAliveAgain) {
  using Change = WriterPresence::Change;
  std::vector<std::string> lines;
  WriterPresence p([&](const std::string& line) { lines.push_back(line); });
  p.update(1, "robot_2", "cohort/vision_2/observation", Change::Alive, 0);
  p.update(2, "robot_2", "cohort/estimator_2/target", Change::Alive, 0);
  p.update(3, "robot_3", "cohort/vision_3/observation", Change::Alive, 0);
  p.update(1, "robot_2", "cohort/vision_2/observation", Change::Lost, 2'000'000'000);
  EXPECT_TRUE(lines.empty());  // robot_2 still has a writer alive
  p.update(2, "", "cohort/estimator_2/target", Change::Lost, 2'001'000'000);  // named by its first update
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0], "dds: robot_2 gone (liveliness lost on cohort/estimator_2/target) at t=2.001 s");
  p.update(4, "robot_2", "cohort/vision_2/observation", Change::Alive, 5'000'000'000);  // restarted
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[1], "dds: robot_2 back (alive on cohort/vision_2/observation) at t=5.000 s");
  p.update(1, "robot_2", "cohort/vision_2/observation", Change::Removed, 12'000'000'000);  // old lease ends
  p.update(3, "robot_3", "cohort/vision_3/observation", Change::Removed, 12'000'000'000);  // ended cleanly
  EXPECT_EQ(lines.size(), 2u);
  const auto counts = p.counts();
  ASSERT_EQ(counts.size(), 1u);
  EXPECT_EQ(counts[0].process, "robot_2");
  EXPECT_EQ(counts[0].gone, 1u);
  EXPECT_EQ(counts[0].back, 1u);
}

TEST(WriterPresence, LivelinessStatusChangesMapToWhatHappenedToTheWriter) {
  EXPECT_EQ(liveliness_change(1, 0), WriterPresence::Change::Alive);     // matched alive
  EXPECT_EQ(liveliness_change(1, -1), WriterPresence::Change::Alive);    // regained
  EXPECT_EQ(liveliness_change(-1, 1), WriterPresence::Change::Lost);     // lease lapsed
  EXPECT_EQ(liveliness_change(-1, 0), WriterPresence::Change::Removed);  // deleted while alive
  EXPECT_EQ(liveliness_change(0, -1), WriterPresence::Change::Removed);  // unmatched after its loss
}

}  // namespace
}  // namespace cohort::dds
