// End to end through the `cohort` binary: exit codes, messages, outputs.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <fstream>

#include "tests/support/cli_run.h"

namespace {

const std::string kCohort = cohort::testing::cohort_binary();
const std::string kSrc = COHORT_SOURCE_DIR;

using Result = cohort::testing::CliResult;

Result run(const std::string& args) {
  return cohort::testing::run_cohort(args);
}

std::string read(const std::string& path) {
  return cohort::testing::read_file(path);
}

}  // namespace

TEST(Cli, RunsASmallGraphAndTracesItsOutputs) {
  const std::string trace = ::testing::TempDir() + std::to_string(getpid()) + "team_trace.jsonl";
  const Result r =
      run("run " + kSrc +
          "/graphs/examples/integrator.yaml --set rate.value=2 --set jitter.sigma=0 --trace " + trace);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("5.000 s simulated"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find('\r'), std::string::npos) << "no progress bar when stderr is not a terminal";
  const std::string t = read(trace);
  // 2.0 until 2.5 s, then -0.5; the integrator sees the previous tick (see the scheduling rules).
  EXPECT_NE(t.find("{\"t\":5.000000000,\"topic\":\"position.out\",\"msg\":{\"value\":3.75"),
            std::string::npos);
}

TEST(Cli, SameSeedSameTraceByteForByte) {
  const std::string a = ::testing::TempDir() + std::to_string(getpid()) + "trace_a.jsonl",
                    b = ::testing::TempDir() + std::to_string(getpid()) + "trace_b.jsonl",
                    c = ::testing::TempDir() + std::to_string(getpid()) + "trace_c.jsonl";
  const std::string g = kSrc + "/graphs/examples/integrator.yaml -q --trace ";
  ASSERT_EQ(run("run " + g + a).code, 0);
  ASSERT_EQ(run("run " + g + b).code, 0);
  ASSERT_EQ(run("run " + g + c + " --seed 8").code, 0);
  EXPECT_EQ(read(a), read(b));
  EXPECT_NE(read(a), read(c));
  EXPECT_GT(read(a).size(), 10000u);
}

TEST(Cli, BadGraphExitsTwoWithEveryErrorOnStderr) {
  const Result r = run("run " + kSrc + "/tests/graphs/bad/multiple_errors.yaml");
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(r.out.empty());
  EXPECT_NE(r.err.find("multiple_errors.yaml:5:21: error: unknown component type 'gian'"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("multiple_errors.yaml:3:39: error: rate 300 Hz"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("multiple_errors.yaml:4:21: error: unknown component type 'widget'"),
            std::string::npos);
  EXPECT_NE(r.err.find("multiple_errors.yaml: 5 errors"), std::string::npos) << r.err;
}

TEST(Cli, CheckValidatesSeveralFiles) {
  const Result ok = run("check " + kSrc + "/graphs/examples/integrator.yaml");
  EXPECT_EQ(ok.code, 0) << ok.err;
  EXPECT_NE(ok.out.find("integrator.yaml: ok (5 components, 4 connections, 1 file)"), std::string::npos)
      << ok.out;
  const Result bad = run("check " + kSrc + "/graphs/examples/integrator.yaml " + kSrc +
                         "/tests/graphs/bad/unknown_type.yaml");
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("unknown_type.yaml:3:11: error:"), std::string::npos);
}

TEST(Cli, ComponentsDocumentsPortsAndParameters) {
  const Result all = run("components");
  ASSERT_EQ(all.code, 0);
  EXPECT_NE(all.out.find("integrator"), std::string::npos);
  const Result one = run("components noise");
  ASSERT_EQ(one.code, 0);
  EXPECT_NE(one.out.find("sigma"), std::string::npos);
  EXPECT_NE(one.out.find("= 1"), std::string::npos);
  EXPECT_NE(one.out.find("[0, 1e+12]"), std::string::npos);
  EXPECT_NE(one.out.find("no direct feedthrough"), std::string::npos);
  const Result unknown = run("components noize");
  EXPECT_EQ(unknown.code, 2);
  EXPECT_NE(unknown.err.find("did you mean 'noise'?"), std::string::npos);
}

TEST(Cli, GraphPrintsGraphviz) {
  const Result r = run("graph " + kSrc + "/graphs/examples/integrator.yaml --dot");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("digraph cohort {", 0), 0u);
  EXPECT_NE(r.out.find("\"total\" -> \"position\" [label=\"out -> in\"];"), std::string::npos) << r.out;
}

TEST(Cli, HelpVersionAndUsageErrors) {
  EXPECT_EQ(run("--version").code, 0);
  EXPECT_NE(run("--version").out.find("cohort 0."), std::string::npos);
  const Result h = run("run --help");
  EXPECT_EQ(h.code, 0);
  EXPECT_NE(h.out.find("--realtime"), std::string::npos);
  EXPECT_EQ(run("").code, 2);
  EXPECT_EQ(run("frobnicate").code, 2);
  EXPECT_EQ(run("run").code, 2);
  const Result missing = run("run /nonexistent/graph.yaml");
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.err.find("cannot read graph file '/nonexistent/graph.yaml'"), std::string::npos);
}

TEST(Cli, RecordsARunThatInfoDescribes) {
  const std::string dir = ::testing::TempDir() + std::to_string(getpid());
  const std::string a = dir + "_a.mcap", b = dir + "_b.mcap";
  const std::string g = kSrc + "/graphs/examples/integrator.yaml --set rate.value=2 -q --record ";
  const Result r = run("run " + g + a);
  ASSERT_EQ(r.code, 0) << r.err;
  ASSERT_EQ(run("run " + g + b).code, 0);
  EXPECT_EQ(read(a), read(b)) << "same graph and seed: the same recording, byte for byte";

  const Result info = run("info " + a);
  ASSERT_EQ(info.code, 0) << info.err;
  EXPECT_NE(info.out.find("duration:    5.000 s"), std::string::npos) << info.out;
  EXPECT_NE(info.out.find("scaled.out           51   10.00 Hz  cohort::msgs::Scalar [omgidl] (cdr)"),
            std::string::npos)
      << info.out;
  EXPECT_NE(info.out.find("position.out        501  100.00 Hz"), std::string::npos) << info.out;
  EXPECT_NE(info.out.find("override.rate.value 2"), std::string::npos) << info.out;
  EXPECT_NE(info.out.find("seed               7"), std::string::npos) << info.out;
  EXPECT_NE(info.out.find("compression: lz4"), std::string::npos) << info.out;
}

TEST(Cli, RecordsOnlyTheChosenTopics) {
  const std::string f = ::testing::TempDir() + std::to_string(getpid()) + "_topics.mcap";
  ASSERT_EQ(run("run " + kSrc + "/graphs/examples/integrator.yaml -q --record " + f +
                " --topics 'scaled.*,rate.out'")
                .code,
            0);
  const Result info = run("info " + f);
  EXPECT_NE(info.out.find("channels:    2"), std::string::npos) << info.out;
  const Result none =
      run("run " + kSrc + "/graphs/examples/integrator.yaml -q --record " + f + " --topics 'nothing.*'");
  EXPECT_EQ(none.code, 2);
  EXPECT_NE(none.err.find("--topics 'nothing.*' matches no topic of the graph"), std::string::npos)
      << none.err;
}

TEST(Cli, InfoOnDamagedOrForeignFiles) {
  const std::string f = ::testing::TempDir() + std::to_string(getpid()) + "_full.mcap";
  ASSERT_EQ(run("run " + kSrc + "/graphs/examples/integrator.yaml -q --record " + f).code, 0);
  const std::string bytes = read(f);
  const std::string cut = f + ".cut";
  std::ofstream(cut, std::ios::binary)
      .write(bytes.data(), static_cast<std::streamsize>(bytes.size() * 2 / 3));
  const Result t = run("info " + cut);
  EXPECT_EQ(t.code, 0) << "a truncated file still yields its complete chunks";
  EXPECT_NE(t.err.find("warning: " + cut + ": truncated"), std::string::npos) << t.err;
  EXPECT_NE(t.out.find("read by scanning"), std::string::npos);

  const std::string text = f + ".txt";
  std::ofstream(text) << "not a recording\n";
  const Result n = run("info " + text);
  EXPECT_EQ(n.code, 2);
  EXPECT_NE(n.err.find("not an MCAP file"), std::string::npos) << n.err;
  EXPECT_EQ(run("info /nonexistent.mcap").code, 2);
}

TEST(Cli, SigintFinishesTheRecordingProperly) {
  const std::string f = ::testing::TempDir() + std::to_string(getpid()) + "_sigint.mcap";
  std::remove(f.c_str());
  // A paced 60 s run, interrupted once it is recording: the file appears after the signal
  // handlers are installed, so a loaded machine that is slow to start cannot make this flaky.
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const std::string graph = kSrc + "/graphs/examples/integrator.yaml";
    std::freopen("/dev/null", "w", stderr);
    execl(kCohort.c_str(), "cohort", "run", graph.c_str(), "--duration", "60", "--realtime", "-q", "--record",
          f.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  for (int i = 0; i < 600 && access(f.c_str(), F_OK) != 0; ++i) usleep(50'000);
  usleep(300'000);  // some messages on the way
  kill(pid, SIGINT);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status)) << "ended by a signal instead of finishing the file";
  EXPECT_EQ(WEXITSTATUS(status), 0) << "a stopped run is not a failure";
  const Result info = run("info " + f);
  ASSERT_EQ(info.code, 0) << info.err;
  EXPECT_NE(info.out.find("indexed)"), std::string::npos) << "summary and footer written: " << info.out;
  EXPECT_TRUE(info.err.empty()) << info.err;
}
