// Formation metrics of the fixture recording against values computed by hand from its poses.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "tests/report/fixture_recording.h"
#include "tools/report/formation_report.h"

namespace cohort::report {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = 180.0 / kPi;

FormationReport report_of(bool follow, MetricsSettings s = {}) {
  const std::string file = ::testing::TempDir() + "report_metrics_" + std::to_string(getpid()) +
                           (follow ? "_follow" : "_track") + ".mcap";
  testing::write_fixture(file, follow);
  record::McapReader reader;
  EXPECT_TRUE(reader.open(file)) << reader.error();
  const RunData run = load_run(reader, false, stderr);
  std::filesystem::remove(file);
  return formation_report(run, formation_series(run, s.min_speed), s);
}

const RobotReport& robot(const FormationReport& r, int id) {
  for (const auto& b : r.robots)
    if (b.id == id) return b;
  throw std::runtime_error("no robot " + std::to_string(id));
}

TEST(Metrics, TeamFiguresInTrackMode) {
  const FormationReport r = report_of(false);
  EXPECT_DOUBLE_EQ(r.duration, 4.0);
  EXPECT_EQ(r.states_topic, "plant.states");  // found beside the ball, not the decoy
  EXPECT_EQ(r.ball_topic, "plant.ball");
  ASSERT_TRUE(r.collisions.has_value());
  EXPECT_EQ(*r.collisions, 1u);
  ASSERT_TRUE(r.min_pair_distance.has_value());
  EXPECT_NEAR(*r.min_pair_distance, 0.5, 1e-12);  // robots 1 and 2 at t = 2
  // Final bearings from the ball: robot 3 at -90, robot 1 at 0, robot 2 at 90 degrees.
  ASSERT_EQ(r.final_angular_gaps_deg.size(), 3u);
  EXPECT_NEAR(r.final_angular_gaps_deg[0], 90.0, 1e-9);
  EXPECT_NEAR(r.final_angular_gaps_deg[1], 90.0, 1e-9);
  EXPECT_NEAR(r.final_angular_gaps_deg[2], 180.0, 1e-9);
  // Robot 1's estimator, skipping its step that merged nothing.
  EXPECT_EQ(r.det_robot, 1);
  EXPECT_DOUBLE_EQ(*r.det_first, 6e-6);
  EXPECT_DOUBLE_EQ(*r.det_last, 5.5e-7);
  EXPECT_TRUE(r.switches.empty());
}

TEST(Metrics, RobotFiguresInTrackMode) {
  const FormationReport r = report_of(false);
  ASSERT_EQ(r.robots.size(), 3u);
  const RobotReport& r1 = robot(r, 1);
  EXPECT_EQ(r1.role, "tracker");
  EXPECT_EQ(r1.mode, "track");
  EXPECT_NEAR(*r1.final_distance, 1.2, 1e-12);
  EXPECT_NEAR(*r1.final_facing_error_deg, 0.0, 1e-9);  // heading pi, ball straight behind
  EXPECT_NEAR(*r1.final_inner_product, -1.0, 1e-12);   // ball moving +x, towards robot 1
  EXPECT_NEAR(r1.final_speed, 0.1, 1e-12);
  ASSERT_TRUE(r1.converged_at.has_value());
  EXPECT_DOUBLE_EQ(*r1.converged_at, 3.0);  // 1.55 m at t = 2, then 1.25 and 1.2

  const RobotReport& r2 = robot(r, 2);
  EXPECT_NEAR(*r2.final_distance, 1.25, 1e-12);
  EXPECT_NEAR(*r2.final_facing_error_deg, -0.1 * kDeg, 1e-9);  // bearing -90, heading -90 + 5.73
  EXPECT_NEAR(*r2.final_inner_product, 0.0, 1e-12);
  ASSERT_TRUE(r2.converged_at.has_value());
  EXPECT_DOUBLE_EQ(*r2.converged_at, 4.0);  // within at t = 1, out at 2 and 3 (1.4 m)

  const RobotReport& r3 = robot(r, 3);
  EXPECT_NEAR(*r3.final_distance, 2.0, 1e-12);
  EXPECT_FALSE(r3.converged_at.has_value());  // never within 0.1 m of 1.2 m
}

TEST(Metrics, DValMovesConvergence) {
  MetricsSettings s;
  s.d_val = 2.0;
  const FormationReport r = report_of(false, s);
  EXPECT_FALSE(robot(r, 1).converged_at.has_value());
  ASSERT_TRUE(robot(r, 3).converged_at.has_value());
  EXPECT_DOUBLE_EQ(*robot(r, 3).converged_at, 3.0);  // 2.5 m at t = 2, 2.0 from t = 3
}

TEST(Metrics, FollowModeMeasuresToTheLeader) {
  const FormationReport r = report_of(true);
  const RobotReport& leader = robot(r, 2);
  EXPECT_EQ(leader.role, "leader");
  EXPECT_EQ(leader.mode, "follow");
  EXPECT_FALSE(leader.final_distance.has_value());
  EXPECT_FALSE(leader.converged_at.has_value());

  const RobotReport& r1 = robot(r, 1);  // at (1.2, 0) heading pi; leader at (0, 1.25)
  EXPECT_EQ(r1.role, "follower");
  ASSERT_TRUE(r1.leader.has_value());
  EXPECT_EQ(*r1.leader, 2);
  const double d = std::hypot(1.2, 1.25);
  EXPECT_NEAR(*r1.final_distance, d, 1e-12);
  EXPECT_NEAR(*r1.final_facing_error_deg, (std::atan2(1.25, -1.2) - kPi) * kDeg, 1e-9);
  EXPECT_NEAR(*r1.final_inner_product, -1.2 / d, 1e-12);  // leader moves +x at 0.2 m/s
  EXPECT_FALSE(r1.converged_at.has_value());

  const RobotReport& r3 = robot(r, 3);  // at (0, -2) heading +90: the leader straight ahead
  EXPECT_NEAR(*r3.final_distance, 3.25, 1e-12);
  EXPECT_NEAR(*r3.final_facing_error_deg, 0.0, 1e-9);

  ASSERT_EQ(r.switches.size(), 3u);
  for (const auto& sw : r.switches) {
    EXPECT_DOUBLE_EQ(sw.time, 2.5);
    EXPECT_EQ(sw.to, msgs::FormationMode::Follow);
    EXPECT_EQ(sw.leader_id, 2);
    EXPECT_EQ(sw.reason.view(), "target lost");
  }
}

TEST(Metrics, JsonHasTheIssuesShape) {
  const auto j = nlohmann::json::parse(report_json(report_of(true)));
  for (const char* k : {"duration_s", "collisions", "min_pair_distance_m", "final_angular_gaps_deg",
                        "det_sigma_merged_first", "det_sigma_merged_last", "robots", "mode_switches"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_DOUBLE_EQ(j["duration_s"].get<double>(), 4.0);
  EXPECT_EQ(j["collisions"].get<int>(), 1);
  EXPECT_DOUBLE_EQ(j["det_sigma_merged_first"].get<double>(), 6e-6);
  ASSERT_EQ(j["robots"].size(), 3u);
  for (const auto& b : j["robots"])
    for (const char* k : {"id", "role", "final_distance_m", "final_facing_error_deg", "final_inner_product",
                          "final_speed_mps", "converged_at_s"})
      EXPECT_TRUE(b.contains(k)) << k;
  EXPECT_EQ(j["robots"][1]["role"], "leader");
  EXPECT_TRUE(j["robots"][1]["final_distance_m"].is_null());
  EXPECT_TRUE(j["robots"][0]["converged_at_s"].is_null());
  ASSERT_EQ(j["mode_switches"].size(), 3u);
  const auto& sw = j["mode_switches"][0];
  EXPECT_DOUBLE_EQ(sw["t_s"].get<double>(), 2.5);
  EXPECT_EQ(sw["from"], "track");
  EXPECT_EQ(sw["to"], "follow");
  EXPECT_EQ(sw["leader"], 2);
  EXPECT_EQ(sw["reason"], "target lost");

  const auto t = nlohmann::json::parse(report_json(report_of(false)));
  EXPECT_DOUBLE_EQ(t["robots"][0]["converged_at_s"].get<double>(), 3.0);
  EXPECT_TRUE(t["robots"][2]["converged_at_s"].is_null());
}

TEST(Metrics, TableNamesEveryRobot) {
  const std::string t = report_table(report_of(true));
  EXPECT_NE(t.find("leader"), std::string::npos);
  EXPECT_NE(t.find("target lost"), std::string::npos);
  EXPECT_NE(t.find("never"), std::string::npos);
}

}  // namespace
}  // namespace cohort::report
