#include <gtest/gtest.h>

#include "components/msgs/robot.h"
#include "components/msgs/mode.h"
#include "framework/core/testing.h"

using namespace cohort;

TEST(Core, CompilesAndRoundTrips) {
  msgs::TeamStates t;
  msgs::RobotState r;
  r.id = 3;
  r.pose = {1.5, -2.0, 0.25};
  t.robots.push_back(r);
  std::vector<std::uint8_t> bytes;
  encode_cdr(t, bytes);
  msgs::TeamStates back;
  ASSERT_TRUE(decode_cdr(bytes.data(), bytes.size(), back));
  EXPECT_EQ(back.robots.size(), 1u);
  EXPECT_EQ(back.robots[0], r);
  std::string idl = idl_schema<msgs::ModeSwitch>();
  EXPECT_NE(idl.find("string<47> reason;"), std::string::npos) << idl;
}
