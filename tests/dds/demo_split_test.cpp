// The demo (graphs/demo.yaml: the ball is kicked behind a barrier, lost, searched for, found) split
// into its processes on the wall clock under `cohort launch`: each process paces itself and the
// team talks over DDS with real latency, so the run is not the single-process one, but its
// outcome is of the same class. 30 s of the story (the team has reconverged by ~20 s in one
// process); `cohort launch --record` records the team from the network (`cohort record`).
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <string>

#include "tests/dds/child_process.h"
#include "tests/support/cli_run.h"

namespace cohort::testing {
namespace {

TEST(DemoSplit, OnTheWallClockTheTeamLosesFindsAndReconvergesOnTheBall) {
  const std::string dir = scratch_path("demo_split", "run");
  std::filesystem::create_directories(dir);
  const std::string graph = std::string(COHORT_SOURCE_DIR) + "/graphs/demo.yaml";
  const CliResult launch = run_cohort("launch " + graph + " --set clock.mode=wall --duration 30 --domain " +
                                      std::to_string(test_domain()) + " --record " + dir + "/team.mcap -q");
  ASSERT_EQ(launch.code, 0) << launch.err;
  const CliResult metrics = run_cohort("metrics " + dir + "/team.mcap --json");
  ASSERT_EQ(metrics.code, 0) << metrics.err;
  const auto m = nlohmann::json::parse(metrics.out);
  EXPECT_EQ(m["collisions"], 0) << metrics.out;
  for (const auto& r : m["robots"]) {
    EXPECT_EQ(r["mode"], "track") << metrics.out;
    EXPECT_NEAR(r["final_distance_m"].get<double>(), 1.2, 0.1) << metrics.out;
  }
  int lost = 0, found = 0;
  for (const auto& s : m["mode_switches"]) {
    lost += s["reason"] == "target lost" ? 1 : 0;
    found += s["reason"] == "target found" ? 1 : 0;
  }
  EXPECT_EQ(lost, 3) << metrics.out;   // every robot switches to follow the searching leader,
  EXPECT_EQ(found, 3) << metrics.out;  // and back when the ball is found
}

}  // namespace
}  // namespace cohort::testing
