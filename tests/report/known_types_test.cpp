// The message types `cohort export` decodes: the port types of the registered components.
#include <gtest/gtest.h>

#include "components/basic/basic.h"
#include "components/msgs/path.h"
#include "components/msgs/scalar.h"
#include "tools/report/known_types.h"

namespace cohort::report {
namespace {

TEST(KnownTypes, AreThePortTypesOfTheRegistryGiven) {
  Registry reg;
  reg.add<basic::Gain>("gain", "k * in");
  const MsgTypes types = reg.message_types();
  ASSERT_EQ(types.size(), 1u);
  EXPECT_EQ(find_msg_type(types, msgs::Scalar::kTypeName), msg_type<msgs::Scalar>());
  EXPECT_EQ(find_msg_type(types, msgs::Detour::kTypeName), nullptr);
}

TEST(KnownTypes, OfThisBinaryHoldWhatEveryComponentPublishes) {
  const MsgTypes& types = registered_types();
  // approach publishes Detour: known without anyone listing it.
  EXPECT_EQ(find_msg_type(types, msgs::Detour::kTypeName), msg_type<msgs::Detour>());
  EXPECT_EQ(find_msg_type(types, msgs::Scalar::kTypeName), msg_type<msgs::Scalar>());
  EXPECT_EQ(find_msg_type(types, "foo::Blob"), nullptr);
  EXPECT_EQ(&registered_types(), &types) << "built once";
}

}  // namespace
}  // namespace cohort::report
