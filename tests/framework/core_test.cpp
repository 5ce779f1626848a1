// Messages (CDR, IDL, JSON, flattening), parameters and the component test harness.
#include <gtest/gtest.h>

#include <cmath>

#include "components/basic/basic.h"
#include "components/msgs/mode.h"
#include "components/msgs/robot.h"
#include "components/msgs/target.h"
#include "framework/core/testing.h"

using namespace cohort;

TEST(Cdr, LayoutFollowsXcdr1AlignmentComputedByHand) {
  msgs::Observation o;
  o.robot_id = 2;
  o.visible = true;
  o.d = 1.5;
  std::vector<std::uint8_t> b;
  encode_cdr(o, b);
  // header 4 | int32 @0 | bool @4 | pad 3 | 9 doubles @8..80 (d, phi, pos x y, cov xx xy yy, stamp)
  ASSERT_EQ(b.size(), 4u + 8u + 8u * 8u);
  EXPECT_EQ(b[0], 0x00);
  EXPECT_EQ(b[1], 0x01);  // CDR little endian
  EXPECT_EQ(b[4], 2);     // robot_id
  EXPECT_EQ(b[8], 1);     // visible
  double d;
  std::memcpy(&d, b.data() + 4 + 8, 8);
  EXPECT_EQ(d, 1.5);
}

TEST(Cdr, RoundTripsSequencesAndStrings) {
  msgs::TeamStates t;
  for (int i = 1; i <= 3; ++i) {
    msgs::RobotState r;
    r.id = i;
    r.pose = {1.0 * i, -2.0 * i, 0.25 * i};
    r.velocity = {0.1, 0.2, 0.3};
    r.stamp = 0.5;
    t.robots.push_back(r);
  }
  std::vector<std::uint8_t> bytes;
  encode_cdr(t, bytes);
  msgs::TeamStates back;
  ASSERT_TRUE(decode_cdr(bytes.data(), bytes.size(), back));
  EXPECT_EQ(back.robots, t.robots);

  msgs::ModeSwitch s;
  s.reason = "target lost";
  s.to = msgs::FormationMode::Follow;
  bytes.clear();
  encode_cdr(s, bytes);
  msgs::ModeSwitch s2;
  ASSERT_TRUE(decode_cdr(bytes.data(), bytes.size(), s2));
  EXPECT_EQ(s2.reason.view(), "target lost");
  EXPECT_EQ(s2.to, msgs::FormationMode::Follow);
}

TEST(Cdr, RejectsTruncatedAndOversizedInput) {
  msgs::TeamStates t;
  t.robots.push_back({});
  std::vector<std::uint8_t> bytes;
  encode_cdr(t, bytes);
  msgs::TeamStates back;
  for (std::size_t n = 0; n < bytes.size(); ++n) EXPECT_FALSE(decode_cdr(bytes.data(), n, back)) << n;
  bytes[4] = 200;  // sequence length beyond the bound of 16
  EXPECT_FALSE(decode_cdr(bytes.data(), bytes.size(), back));
}

namespace {
// Every kind of field after an odd offset: arrays of doubles, bools and int16s, a string and a
// sequence of float arrays.
struct Mixed {
  std::uint8_t tag = 0;
  std::array<double, 2> xy{};
  std::array<bool, 3> flags{};
  std::array<std::int16_t, 2> pair{};
  FixedString<7> name;
  Bounded<std::array<float, 2>, 4> points;
  COHORT_MESSAGE("cohort::test::Mixed", tag, xy, flags, pair, name, points)
};
}  // namespace

TEST(Cdr, LayoutOfArraysStringsAndSequencesComputedByHand) {
  Mixed m;
  m.tag = 7;
  m.xy = {1.5, -2.0};
  m.flags = {true, false, true};
  m.pair = {-3, 4};
  m.name = "ab";
  m.points.push_back({0.5f, 1.0f});
  m.points.push_back({2.0f, 4.0f});
  std::vector<std::uint8_t> b;
  encode_cdr(m, b);
  // header 4 | uint8 @0 | pad 7 | 2 doubles @8 | 3 bools @24 | pad 1 | 2 int16 @28 | string length
  // @32, "ab\0" @36 | pad 1 | count @40 | 2 x 2 floats @44..60
  ASSERT_EQ(b.size(), 4u + 60u);
  EXPECT_EQ(cdr_size(m), b.size());
  auto at = [&](std::size_t rel, auto v) {
    std::memcpy(&v, b.data() + 4 + rel, sizeof v);
    return v;
  };
  EXPECT_EQ(b[4], 7);
  for (std::size_t i = 1; i < 8; ++i) EXPECT_EQ(b[4 + i], 0) << "padding " << i;
  EXPECT_EQ(at(8, 0.0), 1.5);
  EXPECT_EQ(at(16, 0.0), -2.0);
  EXPECT_EQ(b[4 + 24], 1);
  EXPECT_EQ(b[4 + 25], 0);
  EXPECT_EQ(b[4 + 26], 1);
  EXPECT_EQ(at(28, std::int16_t{}), -3);
  EXPECT_EQ(at(30, std::int16_t{}), 4);
  EXPECT_EQ(at(32, std::uint32_t{}), 3u);
  EXPECT_EQ(std::string(reinterpret_cast<const char*>(b.data() + 4 + 36), 3), std::string("ab\0", 3));
  EXPECT_EQ(at(40, std::uint32_t{}), 2u);
  EXPECT_EQ(at(44, 0.0f), 0.5f);
  EXPECT_EQ(at(56, 0.0f), 4.0f);
  Mixed back;
  ASSERT_TRUE(decode_cdr(b.data(), b.size(), back));
  EXPECT_EQ(back.name.view(), "ab");
  EXPECT_EQ(back.points, m.points);
  EXPECT_EQ(back.flags, m.flags);

  // Appended after other bytes: the same encoding, aligned from its own header.
  std::vector<std::uint8_t> after = {9, 9, 9};
  encode_cdr(m, after);
  EXPECT_EQ(std::vector<std::uint8_t>(after.begin() + 3, after.end()), b);
}

TEST(Idl, DefinesDependenciesFirstInModules) {
  const std::string idl = idl_schema<msgs::TeamStates>();
  const auto vec = idl.find("struct Pose2"), team = idl.find("struct TeamStates");
  ASSERT_NE(vec, std::string::npos);
  ASSERT_NE(team, std::string::npos);
  EXPECT_LT(vec, team);
  EXPECT_NE(
      idl.find(
          "module cohort {\nmodule msgs {\nstruct RobotState {\n  int32 id;\n  cohort::msgs::Pose2 pose;"),
      std::string::npos)
      << idl;
  EXPECT_NE(idl.find("sequence<cohort::msgs::RobotState, 16> robots;"), std::string::npos) << idl;
  EXPECT_NE(idl_schema<msgs::ModeSwitch>().find("string<47> reason;"), std::string::npos);
}

TEST(Json, WritesNestedFieldsAndNullForNan) {
  msgs::RobotState r;
  r.id = 1;
  r.pose = {0.5, -1, NAN};
  std::string s;
  append_json(s, r);
  EXPECT_EQ(s,
            "{\"id\":1,\"pose\":{\"x\":0.5,\"y\":-1,\"theta\":null},\"velocity\":{\"vx\":0,\"vy\":0,\"w\":0},"
            "\"stamp\":0}");
}

TEST(Flatten, NamesColumnsByPath) {
  msgs::TeamStates t;
  t.robots.push_back({});
  t.robots.push_back({});
  std::vector<std::string> cols;
  flatten(t, "", [&](const std::string& n, auto) { cols.push_back(n); });
  ASSERT_EQ(cols.size(), 2u * 8u);
  EXPECT_EQ(cols[0], "robots.0.id");
  EXPECT_EQ(cols[9], "robots.1.pose.x");
}

TEST(Params, CheckNamesTheRangeAndUnit) {
  ParamSpec s;
  s.name = "v_max", s.kind = ParamKind::Real, s.unit = "m/s", s.min = 0, s.max = 2;
  EXPECT_EQ(s.check(1.0), "");
  EXPECT_EQ(s.check(std::int64_t{1}), "");
  EXPECT_EQ(s.check(3.0), "parameter 'v_max' = 3 is out of range; allowed [0, 2] m/s");
  EXPECT_EQ(s.check(std::string("x")), "parameter 'v_max' expects a real number");
  EXPECT_NE(s.check(NAN), "");
}

TEST(Harness, DrivesOneComponentAlone) {
  Harness h = Harness::of<basic::Gain>({{"k", 3.0}});
  EXPECT_EQ(h.out<msgs::Scalar>("out"), nullptr);
  h.step(0.0);
  EXPECT_EQ(h.out<msgs::Scalar>("out"), nullptr) << "no input yet, nothing published";
  h.set("in", msgs::Scalar{2.0});
  h.step(0.1);
  ASSERT_NE(h.out<msgs::Scalar>("out"), nullptr);
  EXPECT_EQ(h.out<msgs::Scalar>("out")->value, 6.0);
  EXPECT_EQ(h.writes("out"), 1u);
}

TEST(Harness, StateLivesInTheContext) {
  Harness h = Harness::of<basic::Integrator>({{"initial", 1.0}});
  h.set("in", msgs::Scalar{2.0});
  h.run(3);  // publishes 1, then 1 + 2 * 0.01, ...
  EXPECT_DOUBLE_EQ(h.out<msgs::Scalar>("out")->value, 1.0 + 2 * 2.0 * 0.01);
  h.context().reset_state();
  h.step();
  EXPECT_DOUBLE_EQ(h.out<msgs::Scalar>("out")->value, 1.0);
}

TEST(Harness, RejectsBadParametersAndPortNames) {
  EXPECT_THROW(Harness::of<basic::Gain>({{"kk", 1.0}}), std::invalid_argument);
  EXPECT_THROW(Harness::of<basic::Noise>({{"sigma", -1.0}}), std::invalid_argument);
  Harness h = Harness::of<basic::Gain>();
  EXPECT_THROW(h.set("nope", msgs::Scalar{}), std::invalid_argument);
  EXPECT_THROW(h.set("in", msgs::Pose2{}), std::invalid_argument);
}

TEST(Context, CountsWarningsWithFirstTime) {
  Harness h = Harness::of<basic::Gain>();
  h.context().set_time(5000000, 0);
  h.context().warn("bad input");
  h.context().warn("bad input");
  EXPECT_EQ(h.warnings("bad input"), 2u);
  EXPECT_EQ(h.context().warnings()[0].first_ns, 5000000);
}

TEST(Registry, AbsorbMovesEveryTypeOrNoneWhenOneExists) {
  Registry reg;
  reg.add<basic::Gain>("gain", "k * in");
  Registry more;
  more.add<basic::Sum>("sum", "adds");
  more.add<basic::Gain>("gain", "again");
  EXPECT_THROW(reg.absorb(std::move(more)), std::logic_error);
  EXPECT_EQ(reg.types(), std::vector<std::string>{"gain"});
  Registry fresh;
  fresh.add<basic::Sum>("sum", "adds");
  reg.absorb(std::move(fresh));
  EXPECT_EQ(reg.types(), (std::vector<std::string>{"gain", "sum"}));
  EXPECT_EQ(reg.schema("sum").doc.empty(), false);
}
