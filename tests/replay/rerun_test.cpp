// `cohort rerun` end to end: a simulated run and its rerun are identical (basic graph and the
// paper's Sim 1), a modified rerun names the first diverging channel and field, bad input exits 2.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>

#include "tests/replay/replay_fixture.h"

using namespace cohort::replay_testing;

namespace {

class Rerun : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    file_ = new std::string(scratch("integrator_rerun.mcap"));
    record_graph("graphs/examples/integrator.yaml", *file_);
  }
  static void TearDownTestSuite() {
    std::filesystem::remove(*file_);
    delete file_;
  }
  static std::string* file_;
};
std::string* Rerun::file_ = nullptr;

TEST_F(Rerun, SimulatedRunAndItsRerunAreIdentical) {
  for (const char* names : {"position", "total,position", "jitter", "rate,jitter,total,position,scaled"}) {
    const auto r = run_cohort("rerun " + *file_ + " --components " + names);
    EXPECT_EQ(r.code, 0) << names << "\n" << r.out << r.err;
    EXPECT_EQ(r.out, "identical\n") << names << "\n" << r.err;
  }
}

TEST_F(Rerun, ModifiedComponentDivergesOnItsOutputField) {
  // scaled = k * position at 10 Hz; with k = 3 instead of 2 the first divergence is the first
  // non-zero position, and the rerun value is 1.5 times the recorded one.
  const auto r = run_cohort("rerun " + *file_ + " --components scaled --set scaled.k=3");
  EXPECT_EQ(r.code, 1) << r.out << r.err;
  std::smatch m;
  const std::string out = r.out;
  ASSERT_TRUE(std::regex_search(
      out, m,
      std::regex("^t=([0-9.]+) s channel=scaled\\.out field=([a-z_]+) recorded=(\\S+) rerun=(\\S+)\n$")))
      << out;
  EXPECT_GT(std::stod(m[1]), 0.0);
  EXPECT_NEAR(std::stod(m[4]), 1.5 * std::stod(m[3]), 1e-12 * std::abs(std::stod(m[4])));
  // The re-executed component's noise seed is kept: rerunning noise with a different sigma
  // diverges at the very first sample, on the noise channel.
  const auto n = run_cohort("rerun " + *file_ + " --components jitter --set jitter.sigma=0.1");
  EXPECT_EQ(n.code, 1) << n.out << n.err;
  EXPECT_EQ(n.out.rfind("t=0.000000 s channel=jitter.out field=", 0), 0u) << n.out;
}

TEST_F(Rerun, BadInputIsRefusedClearly) {
  const auto unknown = run_cohort("rerun " + *file_ + " --components nosuch");
  EXPECT_EQ(unknown.code, 2);
  EXPECT_NE(unknown.err.find("no component 'nosuch'"), std::string::npos) << unknown.err;
  EXPECT_NE(unknown.err.find("position"), std::string::npos) << unknown.err;
  const auto missing = run_cohort("rerun /nonexistent.mcap --components position");
  EXPECT_EQ(missing.code, 2) << missing.err;
  // A recording without the inputs of the named component says which channel is missing.
  const std::string partial = scratch("partial.mcap");
  record_graph("graphs/examples/integrator.yaml", partial, {}, 1.0, "position.*,scaled.*");
  const auto lacking = run_cohort("rerun " + partial + " --components position");
  EXPECT_EQ(lacking.code, 2) << lacking.out;
  EXPECT_NE(lacking.err.find("no channel 'total.out'"), std::string::npos) << lacking.err;
  const auto fine = run_cohort("rerun " + partial + " --components scaled");
  EXPECT_EQ(fine.code, 0) << fine.err;
  EXPECT_EQ(fine.out, "identical\n");
  std::filesystem::remove(partial);
}

TEST_F(Rerun, OtherComponentsAreNotRunButFedFromTheRecording) {
  // Changing a component that is not re-executed changes nothing: its outputs come from the file.
  const auto r = run_cohort("rerun " + *file_ + " --components position --set rate.value=5");
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_EQ(r.out, "identical\n") << r.err;
  // Re-executing it too diverges at its first step (total.in mixing re-executed and recorded
  // sources would be refused, so its other source is re-executed as well).
  const auto d = run_cohort("rerun " + *file_ + " --components rate,jitter,total --set rate.value=5");
  EXPECT_EQ(d.code, 1);
  EXPECT_EQ(d.out.rfind("t=0.000000 s channel=rate.out field=", 0), 0u) << d.out;
}

TEST(RerunSim1, NmpfcOnItsRecordedInputsIsIdentical) {
  const std::string file = scratch("sim1.mcap");
  record_graph("graphs/paper/sim1_convergence.yaml", file, {}, 0.5);
  const auto r = run_cohort("rerun " + file + " --components nmpfc_1");
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_EQ(r.out, "identical\n") << r.err;
  const auto two = run_cohort("rerun " + file + " --components estimator_2,nmpfc_2");
  EXPECT_EQ(two.code, 0) << two.out << two.err;
  EXPECT_EQ(two.out, "identical\n") << two.err;
  // A different distance to keep changes nmpfc_1's very first command.
  const auto d = run_cohort("rerun " + file + " --components nmpfc_1 --set nmpfc_1.d_val=2.0");
  EXPECT_EQ(d.code, 1) << d.err;
  EXPECT_EQ(d.out.rfind("t=0.000000 s channel=nmpfc_1.cmd field=", 0), 0u) << d.out;
  std::filesystem::remove(file);
}

}  // namespace
