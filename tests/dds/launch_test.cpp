// cohort launch as a supervisor of real processes: prefixed output, Ctrl-C, restarts; each test in
// its own DDS domain (test_domain).
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <fstream>
#include <map>
#include <string>
#include <thread>

#include "tests/dds/child_process.h"
#include "tests/dds/split_support.h"
#include "tests/support/cli_run.h"

namespace cohort::testing {
namespace {

using namespace std::chrono_literals;

const std::string kSim1 = std::string(COHORT_SOURCE_DIR) + "/graphs/paper/sim1_convergence.yaml";

std::string domain() {
  return std::to_string(test_domain());
}

/// Waits at most `timeout` until `file` holds every one of `texts`.
bool wait_for_text(const std::string& file, const std::vector<std::string>& texts,
                   std::chrono::seconds timeout) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < until) {
    const std::string now = read_file(file);
    bool all = true;
    for (const std::string& t : texts) all = all && now.find(t) != std::string::npos;
    if (all) return true;
    std::this_thread::sleep_for(50ms);
  }
  return false;
}

bool alive(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  if (!std::getline(stat, line)) return false;
  const std::size_t close = line.rfind(')');
  return close != std::string::npos && close + 2 < line.size() && line[close + 2] != 'Z';
}

TEST(Launch, OutputIsPrefixedAndCtrlCStopsEveryProcess) {
  const std::string out = scratch_path("launch", "sigint.out"), err = scratch_path("launch", "sigint.err");
  ChildProcess launch({cohort_binary(), "launch", kSim1, "--domain", domain(), "--realtime"}, out, err);
  // Progress lines come about once a second from each process.
  ASSERT_TRUE(wait_for_text(
      err, {"[plant] progress: ", "[robot_1] progress: ", "[robot_2] progress: ", "[robot_3] progress: "},
      20s))
      << read_file(err);
  const std::map<std::string, pid_t> children = processes_of(launch.pid());
  ASSERT_EQ(children.size(), 4u) << read_file(err);
  launch.signal(SIGINT);
  EXPECT_EQ(launch.wait(10s), 0) << read_file(err);
  const std::string text = read_file(err);
  EXPECT_NE(text.find("launch: stopping every process"), std::string::npos) << text;
  for (const auto& [name, pid] : children) {
    EXPECT_NE(text.find("[" + name + "] " + kSim1 + " [" + name + "]: "), std::string::npos) << text;
    EXPECT_FALSE(alive(pid)) << name;
  }
  EXPECT_NE(text.find("(stopped)"), std::string::npos) << text;
  EXPECT_NE(text.find("launch: every process stopped"), std::string::npos) << text;
  EXPECT_TRUE(processes_with({"--domain", domain(), "--process"}).empty());
  // Every line of launch's own output or a child's, nothing unprefixed from a child.
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);)
    EXPECT_TRUE(line.rfind("[", 0) == 0 || line.rfind("launch: ", 0) == 0) << line;
}

TEST(Launch, AProcessRestartedOnTheWallClockRejoins) {
  // Two processes on the wall clock: a source and the integrator that reads it.
  const std::string graph = scratch_path("launch", "pair.yaml");
  std::ofstream(graph)
      << "clock: {mode: wall, step: 0.01, duration: 5}\n"
         "components:\n"
         "  - {name: source, type: constant, rate: 100, params: {value: 1.0}, process: src}\n"
         "  - {name: position, type: integrator, rate: 100, process: sink}\n"
         "connections:\n"
         "  - {from: source.out, to: position.in}\n";
  const std::string out = scratch_path("launch", "restart.out"), err = scratch_path("launch", "restart.err");
  ChildProcess launch({cohort_binary(), "launch", graph, "--domain", domain(), "--restart", "src=1"}, out,
                      err);
  std::map<std::string, pid_t> children;
  for (int i = 0; i < 100 && children.size() < 2; ++i) {
    std::this_thread::sleep_for(50ms);
    children = processes_of(launch.pid());
  }
  ASSERT_EQ(children.size(), 2u) << read_file(err);
  std::this_thread::sleep_for(1500ms);
  ASSERT_EQ(kill(children.at("src"), SIGKILL), 0);
  EXPECT_EQ(launch.wait(20s), 0) << read_file(err);
  const std::string text = read_file(err);
  EXPECT_NE(text.find("launch: src was killed by signal 9 (SIGKILL); restarting it"), std::string::npos)
      << text;
  EXPECT_NE(text.find("[sink] process src rejoined the run"), std::string::npos) << text;
  // The restarted source ran to its end; the integrator heard it again (it received from both).
  EXPECT_NE(text.find("[src] " + graph + " [src]: 5.000 s on the wall clock"), std::string::npos) << text;
  EXPECT_NE(text.find("[sink] dds: source.out <- cohort/source/out: "), std::string::npos) << text;
  EXPECT_NE(text.find("launch: every process finished"), std::string::npos) << text;
}

}  // namespace
}  // namespace cohort::testing
