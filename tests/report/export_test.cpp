// CSV export of a recording with known values: files, headers, rows, values, unknown schemas.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/report/fixture_recording.h"
#include "tools/report/csv_export.h"

namespace cohort::report {
namespace {

std::string scratch(const std::string& name) {
  return ::testing::TempDir() + "report_" + std::to_string(getpid()) + "_" + name;
}

std::vector<std::vector<std::string>> read_csv(const std::string& path) {
  std::ifstream f(path);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(f, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, ',')) cells.push_back(c);
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    rows.push_back(cells);
  }
  return rows;
}

std::size_t column(const std::vector<std::string>& header, const std::string& name) {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return i;
  ADD_FAILURE() << "no column " << name;
  return 0;
}

class Export : public ::testing::Test {
 protected:
  void SetUp() override {
    file_ = scratch("export.mcap");
    dir_ = scratch("export_csv");
    std::filesystem::remove_all(dir_);
    testing::write_fixture(file_, true);
    ASSERT_TRUE(reader_.open(file_)) << reader_.error();
    std::string error;
    ASSERT_TRUE(export_csv(reader_, registered_types(), dir_, result_, error, false, stderr)) << error;
  }
  void TearDown() override {
    std::filesystem::remove_all(dir_);
    std::filesystem::remove(file_);
  }
  std::string file_, dir_;
  record::McapReader reader_;
  ExportResult result_;
};

TEST_F(Export, WritesOneFilePerChannel) {
  EXPECT_EQ(result_.files.size(), reader_.channels().size());
  for (const auto& f : result_.files) {
    EXPECT_TRUE(std::filesystem::exists(f.path)) << f.path;
    EXPECT_EQ(std::filesystem::path(f.path).filename().string(), csv_file_name(f.topic));
  }
  EXPECT_TRUE(std::filesystem::exists(dir_ + "/plant.states.csv"));
  EXPECT_EQ(csv_file_name("a/b c"), "a_b_c.csv");
}

TEST_F(Export, FlattensTeamStatesWithTimeFirst) {
  const auto rows = read_csv(dir_ + "/plant.states.csv");
  ASSERT_EQ(rows.size(), 6u);  // header + t = 0..4
  const auto& h = rows[0];
  ASSERT_FALSE(h.empty());
  EXPECT_EQ(h[0], "log_time_s");
  EXPECT_EQ(h[1], "robots.0.id");
  EXPECT_EQ(h[2], "robots.0.pose.x");
  // 3 robots x (id, pose x y theta, velocity vx vy w, stamp) + time
  EXPECT_EQ(h.size(), 1u + 3u * 8u);
  const auto x1 = column(h, "robots.1.pose.x"), y1 = column(h, "robots.1.pose.y"),
             id2 = column(h, "robots.2.id");
  const auto th1 = column(h, "robots.1.pose.theta");
  // Row for t = 2: robot 2 at (1.5, 0.9).
  EXPECT_EQ(rows[3][0], "2");
  EXPECT_EQ(rows[3][x1], "1.5");
  EXPECT_EQ(rows[3][y1], "0.9");
  EXPECT_EQ(rows[3][id2], "3");
  EXPECT_DOUBLE_EQ(std::stod(rows[3][th1]), testing::kHeading2);  // shortest round-trip text
  for (std::size_t r = 1; r < rows.size(); ++r) {
    EXPECT_EQ(rows[r].size(), h.size()) << "row " << r;
    EXPECT_EQ(std::stod(rows[r][0]), static_cast<double>(r - 1));
  }
}

TEST_F(Export, WritesStringsAndEnums) {
  const auto rows = read_csv(dir_ + "/mode_switch_1.switches.csv");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0][0], "log_time_s");
  EXPECT_EQ(rows[1][0], "2.5");
  EXPECT_EQ(rows[1][column(rows[0], "reason")], "target lost");
  EXPECT_EQ(rows[1][column(rows[0], "to")], "1");  // FormationMode::Follow
  EXPECT_EQ(rows[1][column(rows[0], "leader_id")], "2");
}

TEST_F(Export, UnknownSchemaIsKeptAsHexWithAWarning) {
  const auto rows = read_csv(dir_ + "/custom.blob.csv");
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"log_time_s", "data_hex"}));
  EXPECT_EQ(rows[1][0], "1");
  EXPECT_EQ(rows[1][1], "7b2261223a20317d");  // {"a": 1}
  ASSERT_EQ(result_.warnings.size(), 1u);
  EXPECT_NE(result_.warnings[0].find("custom.blob"), std::string::npos);
  EXPECT_NE(result_.warnings[0].find("foo::Blob"), std::string::npos);
}

TEST(ExportErrors, AnUnwritableDirectoryIsAnError) {
  const std::string file = scratch("export_err.mcap");
  testing::write_fixture(file, false);
  record::McapReader reader;
  ASSERT_TRUE(reader.open(file));
  ExportResult result;
  std::string error;
  EXPECT_FALSE(export_csv(reader, registered_types(), file + "/sub", result, error, false,
                          stderr));  // a file as parent
  EXPECT_NE(error.find("cannot create"), std::string::npos) << error;
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace cohort::report
