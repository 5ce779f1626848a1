// `cohort export`, `cohort metrics` and `cohort plot` end to end through the binary, on the
// fixture recording, and on a short recorded Sim 1.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "framework/record/mcap_reader.h"
#include "tests/report/fixture_recording.h"
#include "tests/support/cli_run.h"

namespace {

const std::string kCohort = cohort::testing::cohort_binary();
const std::string kSrc = COHORT_SOURCE_DIR;

using Result = cohort::testing::CliResult;

std::string scratch(const std::string& name) {
  return cohort::testing::scratch_path("report_cli", name);
}

std::string read(const std::string& path) {
  return cohort::testing::read_file(path);
}

Result run(const std::string& args) {
  return cohort::testing::run_cohort(args);
}

class ReportCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    file_ = scratch("fixture.mcap");
    cohort::report::testing::write_fixture(file_, true);
  }
  static void TearDownTestSuite() { std::filesystem::remove(file_); }
  static std::string file_;
};
std::string ReportCli::file_;

TEST_F(ReportCli, ExportWritesCsvPerChannel) {
  const std::string dir = scratch("csv");
  const Result r = run("export " + file_ + " --format csv --out " + dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("15 channels"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("warning: channel 'custom.blob'"), std::string::npos) << r.err;
  const std::string ball = read(dir + "/plant.ball.csv");
  EXPECT_EQ(ball.substr(0, ball.find('\n')),
            "log_time_s,present,position.x,position.y,velocity.x,velocity.y,stamp");
  EXPECT_NE(ball.find("\n3,1,0,0,1,0,3\n"), std::string::npos) << ball;
  std::filesystem::remove_all(dir);
}

TEST_F(ReportCli, ExportRefusesOtherFormats) {
  EXPECT_EQ(run("export " + file_ + " --format parquet --out " + scratch("x")).code, 2);
}

TEST_F(ReportCli, MetricsJsonOnStdout) {
  const Result r = run("metrics " + file_ + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["collisions"], 1);
  EXPECT_DOUBLE_EQ(j["min_pair_distance_m"].get<double>(), 0.5);
  EXPECT_EQ(j["robots"][1]["role"], "leader");
  EXPECT_EQ(j["mode_switches"].size(), 3u);
  // --d-val moves the reference of converged_at: robot 3 is 2.5 m from the ball at t = 2 (track),
  // then 3.4 and 3.25 m from the leader (follow).
  const auto k = nlohmann::json::parse(run("metrics " + file_ + " --json --d-val 3.32").out);
  EXPECT_DOUBLE_EQ(k["d_val_m"].get<double>(), 3.32);
  EXPECT_DOUBLE_EQ(k["robots"][2]["converged_at_s"].get<double>(), 3.0);
}

TEST_F(ReportCli, MetricsTableForPeople) {
  const Result r = run("metrics " + file_);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("min pair distance  0.500 m"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("target lost"), std::string::npos) << r.out;
}

TEST_F(ReportCli, PlotWritesSvgAndPng) {
  const std::string dir = scratch("plots");
  const Result r = run("plot " + file_ + " --out " + dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err.find('\r'), std::string::npos) << "no progress bar when stderr is not a terminal";
  for (const char* n : {"xy_paths", "distance", "det_sigma_merged", "inner_product_facing"}) {
    const std::string svg = read(dir + "/" + n + ".svg");
    const std::string png = read(dir + "/" + n + ".png");
    EXPECT_NE(svg.find("<svg"), std::string::npos) << n;
    EXPECT_NE(svg.find("</svg>"), std::string::npos) << n;
    ASSERT_GT(png.size(), 1000u) << n;
    EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << n;
  }
  EXPECT_NE(read(dir + "/robot_1.dat").find("\n4 1.2 0 "), std::string::npos);
  // The XY figure fills the obstacles: the disc's outline starts at angle 0, (5.5, 5); the box
  // turned by 90 degrees has its corner (+x, +y) of its own frame at (-4 - 0.5, 4 + 1).
  const std::string obstacles = read(dir + "/obstacles.dat");
  EXPECT_NE(obstacles.find("\n5.5 5\n"), std::string::npos) << obstacles;
  EXPECT_NE(obstacles.find("\n-4.5 5\n"), std::string::npos) << obstacles;
  EXPECT_NE(read(dir + "/plot.gp").find("for [i=0:1] 'obstacles.dat' index i"), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(ReportCliErrors, BadFilesExitTwoWithAClearError) {
  const std::string text = scratch("not.mcap");
  std::ofstream(text) << "hello, not a recording\n";
  for (const char* cmd : {"export", "metrics", "plot"}) {
    const std::string out = std::string(" --out ") + scratch("out");
    const std::string extra = std::string(cmd) == "metrics" ? "" : out;
    Result r = run(std::string(cmd) + " " + text + extra);
    EXPECT_EQ(r.code, 2) << cmd;
    EXPECT_NE(r.err.find("not an MCAP file"), std::string::npos) << cmd << ": " << r.err;
    r = run(std::string(cmd) + " " + scratch("missing.mcap") + extra);
    EXPECT_EQ(r.code, 2) << cmd;
    EXPECT_NE(r.err.find("no such file"), std::string::npos) << cmd << ": " << r.err;
  }
  std::filesystem::remove(text);
}

// A real recording: a few simulated seconds of Sim 1.
TEST(ReportCliRecorded, Sim1ShortRun) {
  if (run("run --help").out.find("--record") == std::string::npos)
    GTEST_SKIP() << "cohort run has no --record yet";
  const std::string file = scratch("sim1.mcap");
  Result r = run("run " + kSrc + "/graphs/paper/sim1_convergence.yaml --duration 3 --record " + file);
  ASSERT_EQ(r.code, 0) << r.err;
  r = run("metrics " + file + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["duration_s"].get<double>(), 3.0, 0.05);
  ASSERT_EQ(j["robots"].size(), 3u);
  EXPECT_EQ(j["collisions"], 0);
  EXPECT_EQ(j["sources"]["states"], "plant.states");
  for (const auto& b : j["robots"]) {
    EXPECT_EQ(b["role"], "tracker");
    // They start 3.5-3.9 m from the ball and approach it.
    EXPECT_LT(b["final_distance_m"].get<double>(), 3.9);
  }
  EXPECT_GT(j["det_sigma_merged_first"].get<double>(), j["det_sigma_merged_last"].get<double>());
  const std::string dir = scratch("sim1_plots");
  r = run("plot " + file + " --out " + dir);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(dir + "/xy_paths.png"));
  std::filesystem::remove_all(dir);
  std::filesystem::remove(file);
}

// Every channel of a recorded demo is a message type some component publishes, so export decodes
// each into columns (approach_N.detour included) and writes none as raw bytes.
TEST(ReportCliRecorded, DemoExportsEveryChannelAsColumns) {
  const std::string file = scratch("demo.mcap");
  Result r = run("run " + kSrc + "/graphs/demo.yaml --duration 2 --record " + file + " -q");
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string dir = scratch("demo_csv");
  r = run("export " + file + " --format csv --out " + dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err.find("data_hex"), std::string::npos) << r.err;
  cohort::record::McapReader reader;
  ASSERT_TRUE(reader.open(file)) << reader.error();
  ASSERT_NE(reader.find_channel("approach_1.detour"), nullptr);
  const auto& counts = reader.statistics().channel_message_counts;
  std::size_t with_messages = 0;
  for (const auto& [id, channel] : reader.channels()) {
    const std::string csv = read(dir + "/" + channel.topic + ".csv");
    ASSERT_FALSE(csv.empty()) << channel.topic << ": no CSV";
    const std::string header = csv.substr(0, csv.find('\n'));
    EXPECT_EQ(header.rfind("log_time_s", 0), 0u) << channel.topic << ": " << header;
    EXPECT_EQ(header.find("data_hex"), std::string::npos) << channel.topic << ": " << header;
    const auto n = counts.find(id);
    const std::uint64_t messages = n == counts.end() ? 0 : n->second;
    EXPECT_EQ(static_cast<std::uint64_t>(std::count(csv.begin(), csv.end(), '\n')), 1 + messages)
        << channel.topic << ": a row per message";
    // Columns come from the messages, or from the type's fixed fields for a channel without any;
    // plant.boxes holds only a sequence, empty in the demo (no boxes), which adds no column.
    if (channel.topic == "plant.boxes") {
      EXPECT_EQ(header, "log_time_s") << channel.topic;
      continue;
    }
    if (messages > 0) ++with_messages;
    EXPECT_NE(header.find(','), std::string::npos) << channel.topic << ": no columns";
  }
  EXPECT_GT(with_messages, reader.channels().size() / 2);
  const std::string detour = read(dir + "/approach_1.detour.csv");
  EXPECT_EQ(detour.substr(0, detour.find('\n')),
            "log_time_s,robot_id,active,waypoint.x,waypoint.y,goal.x,goal.y,revision,stamp");
  std::filesystem::remove_all(dir);
  std::filesystem::remove(file);
}

}  // namespace
