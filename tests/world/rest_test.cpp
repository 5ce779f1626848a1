// Robots come to rest around a still ball under the real replicas' noisy cameras: Real 1, Real 2,
// Real 4 and a noisy team of five, each from its printed start and two jittered ones (the full
// table over ten seeds: world_rest_report). Thresholds: tests/world/rest_outcome.h.
#include <gtest/gtest.h>

#include <string>

#include "tests/world/rest_outcome.h"

namespace cohort::world_test {
namespace {

class AtRest : public ::testing::TestWithParam<std::tuple<std::size_t, int>> {};

TEST_P(AtRest, StandStillOnTheRingFacingTheBall) {
  const auto [which, seed] = GetParam();
  const RestOutcome o = judge_rest(run_rest_case(rest_cases()[which], seed));
  EXPECT_EQ(rest_failures(o), "");
  EXPECT_LT(o.speed, 0.05);  // [m/s]
}

INSTANTIATE_TEST_SUITE_P(NoisyVision, AtRest,
                         ::testing::Combine(::testing::Range<std::size_t>(0, 4), ::testing::Range(0, 3)),
                         [](const ::testing::TestParamInfo<std::tuple<std::size_t, int>>& i) {
                           return std::string(rest_cases()[std::get<0>(i.param)].name) +
                                  (std::get<1>(i.param) ? "_seed" + std::to_string(std::get<1>(i.param))
                                                        : "_printed");
                         });

}  // namespace
}  // namespace cohort::world_test
