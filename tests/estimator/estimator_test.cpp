// The estimator component through the Harness: which observations it takes.
#include "components/estimator/estimator.h"

#include <gtest/gtest.h>

#include "framework/core/testing.h"

namespace cohort {
namespace {

msgs::Observation seen(int id, double x, double y, double var = 0.01) {
  msgs::Observation o;
  o.robot_id = id;
  o.visible = true;
  o.position = {x, y};
  o.covariance = {var, 0, var};
  return o;
}

TEST(Estimator, FusesItsOwnAndItsMatesObservations) {
  auto h = Harness::of<Estimator>({{"id", std::int64_t{1}}});
  h.step(0.0);
  EXPECT_FALSE(h.out<msgs::TargetEstimate>("target")->visible);
  h.set("own", seen(1, 1.0, 1.0));
  h.set("mates", seen(2, 1.0, 1.0), 0);
  h.set("mates", seen(3, 1.0, 1.0), 1);
  h.step();
  const auto* t = h.out<msgs::TargetEstimate>("target");
  EXPECT_TRUE(t->visible);
  EXPECT_EQ(t->robot_id, 1);
  EXPECT_EQ(t->observers, 3);
  EXPECT_NEAR(t->position.x, 1.0, 1e-12);
  const auto* m = h.out<msgs::MergedCovariance>("merged");
  EXPECT_EQ(m->observers, 3);
  EXPECT_NEAR(m->covariance.xx, (0.01 + 1e-6) / 3, 1e-12);
  EXPECT_NEAR(m->det, m->covariance.xx * m->covariance.yy, 1e-18);
}

TEST(Estimator, UsesEachObservationOnceAndDropsStaleOnes) {
  auto h = Harness::of<Estimator>({{"id", std::int64_t{1}}, {"max_age", 0.1}});
  h.step(0.0);
  h.set("own", seen(1, 0.0, 0.0));
  h.step();  // t = 0.04
  EXPECT_EQ(h.out<msgs::TargetEstimate>("target")->observers, 1);
  h.step();  // nothing new
  EXPECT_EQ(h.out<msgs::TargetEstimate>("target")->observers, 0);
  EXPECT_NEAR(h.out<msgs::TargetEstimate>("target")->time_since_seen, 0.04, 1e-9);
  h.set("mates", seen(2, 0.0, 0.0));  // published at 0.08, read at 0.24: too old
  h.run(4);
  EXPECT_EQ(h.out<msgs::TargetEstimate>("target")->observers, 0);
}

TEST(Estimator, LeavesOutAMateThatLeftTheTeamOrIsMissing) {
  auto h = Harness::of<Estimator>({{"id", std::int64_t{1}}});
  msgs::TeamStates team;
  msgs::RobotState r;
  r.id = 1;
  team.robots.push_back(r);
  r.id = 2;
  team.robots.push_back(r);
  h.set("team", team);
  h.set("own", seen(1, 0.0, 0.0));
  h.set("mates", seen(2, 0.0, 0.0), 0);
  h.set("mates", seen(3, 0.0, 0.0), 1);  // robot 3 is not in the team
  h.clear("mates", 2);                   // a third mate connected but silent
  h.step(0.0);
  EXPECT_EQ(h.out<msgs::TargetEstimate>("target")->observers, 2);
}

TEST(Estimator, IgnoresItsOwnObservationOnAMateConnectionAndBadCovariances) {
  auto h = Harness::of<Estimator>({{"id", std::int64_t{1}}});
  h.set("own", seen(1, 0.0, 0.0));
  h.set("mates", seen(1, 0.0, 0.0), 0);
  msgs::Observation bad = seen(2, 0.0, 0.0);
  bad.covariance = {0.01, 0.5, 0.01};  // not positive definite
  h.set("mates", bad, 1);
  h.step(0.0);
  EXPECT_EQ(h.out<msgs::TargetEstimate>("target")->observers, 1);
  EXPECT_EQ(h.warnings("estimator: a mates connection carries this robot's own observation; ignored"), 1u);
  EXPECT_EQ(h.warnings("estimator: observation with a non-finite or invalid covariance ignored"), 1u);
}

TEST(Estimator, BestBallModeUsesOneObservation) {
  auto h = Harness::of<Estimator>({{"id", std::int64_t{2}}, {"mode", std::string("best_ball")}});
  h.set("own", seen(2, 0.0, 0.0, 0.04));
  h.set("mates", seen(1, 0.05, 0.0, 0.01));
  h.step(0.0);
  EXPECT_EQ(h.out<msgs::TargetEstimate>("target")->observers, 1);
  EXPECT_NEAR(h.out<msgs::TargetEstimate>("target")->position.x, 0.05, 1e-12);  // the more certain one
  EXPECT_EQ(h.out<msgs::MergedCovariance>("merged")->observers, 2);
}

TEST(Estimator, RejectsAnUnknownMode) {
  EXPECT_THROW(Harness::of<Estimator>({{"id", std::int64_t{1}}, {"mode", std::string("average")}}),
               std::invalid_argument);
}

}  // namespace
}  // namespace cohort
