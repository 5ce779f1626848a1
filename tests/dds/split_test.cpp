// A graph split into processes (`cohort run --process`, `cohort launch`) over real Cyclone DDS
// between real processes on loopback, each test in its own DDS domain (test_domain). On the
// simulated clock the processes run in lockstep: the split run records what one process records.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "components/msgs/scalar.h"
#include "framework/core/msg_type.h"
#include "tests/dds/child_process.h"
#include "tests/dds/split_support.h"
#include "tests/support/cli_run.h"
#include "tests/support/graph_run.h"

namespace cohort::testing {
namespace {

using namespace std::chrono_literals;

const std::string kSim1 = std::string(COHORT_SOURCE_DIR) + "/graphs/paper/sim1_convergence.yaml";
const std::vector<std::string> kTeam = {"plant", "robot_1", "robot_2", "robot_3"};

std::string domain() {
  return std::to_string(test_domain());
}

/// `cohort run GRAPH --process NAME --domain D ARGS...` as a child process.
std::unique_ptr<ChildProcess> start_process(const std::string& graph, const std::string& name,
                                            const std::vector<std::string>& args = {}) {
  std::vector<std::string> argv = {cohort_binary(), "run", graph, "--process", name, "--domain", domain()};
  argv.insert(argv.end(), args.begin(), args.end());
  return std::make_unique<ChildProcess>(argv, scratch_path("split", name + ".out"),
                                        scratch_path("split", name + ".err"));
}

std::string err_of(const std::string& name) {
  return read_file(scratch_path("split", name + ".err"));
}

/// Every channel of `split` equals the one of `whole`: the same messages, log and publish times,
/// and every field decoded.
void expect_same_channels(const Channels& whole, const Channels& split) {
  ASSERT_EQ(whole.schema, split.schema);
  const auto types = all_components().message_types();
  for (const auto& [topic, messages] : whole.messages) {
    const std::vector<Recorded>& other = split.messages.at(topic);
    ASSERT_EQ(messages.size(), other.size()) << topic;
    const MsgType* type = types.at(whole.schema.at(topic));
    auto a = type->make_slot(type);
    auto b = type->make_slot(type);
    for (std::size_t i = 0; i < messages.size(); ++i) {
      ASSERT_EQ(messages[i].log_time, other[i].log_time) << topic << " message " << i;
      ASSERT_EQ(messages[i].publish_time, other[i].publish_time) << topic << " message " << i;
      ASSERT_TRUE(type->decode_cdr(messages[i].data.data(), messages[i].data.size(), a->data)) << topic;
      ASSERT_TRUE(type->decode_cdr(other[i].data.data(), other[i].data.size(), b->data)) << topic;
      ASSERT_TRUE(type->equal(a->data, b->data))
          << topic << " message " << i << " at " << messages[i].log_time << " ns";
    }
  }
}

TEST(Lockstep, Sim1SplitIntoFourProcessesRecordsWhatOneProcessRecords) {
  const std::string dir = scratch_path("split", "sim1");
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const CliResult split =
      run_cohort("launch " + kSim1 + " --domain " + domain() + " --record " + dir + "/team.mcap");
  ASSERT_EQ(split.code, 0) << split.err;
  const CliResult one = run_cohort("run " + kSim1 + " --record " + dir + "/whole.mcap -q");
  ASSERT_EQ(one.code, 0) << one.err;

  // The processes' own recordings, merged into one file by launch and then removed.
  const Channels whole = read_channels({dir + "/whole.mcap"});
  expect_same_channels(whole, read_channels({dir + "/team.mcap"}));
  EXPECT_FALSE(std::filesystem::exists(dir + "/team.mcap.parts")) << split.err;
  EXPECT_NE(split.err.find("launch: recorded "), std::string::npos) << split.err;
  EXPECT_EQ(whole.messages.size(), 20u);
  EXPECT_EQ(whole.messages.at("nmpfc_2.cmd").size(), 201u);  // 20 s at 10 Hz
  // The merged file re-creates the run: its metadata is the whole graph's, not one process's.
  const CliResult rerun = run_cohort("rerun " + dir + "/team.mcap --components nmpfc_2,estimator_3");
  EXPECT_EQ(rerun.code, 0) << rerun.out << rerun.err;
  // Every line of each process came through launch with its name in front.
  for (const std::string& p : kTeam)
    EXPECT_NE(split.err.find("[" + p + "] lockstep: " + p + ": "), std::string::npos) << split.err;
}

TEST(Lockstep, AProcessKilledMidRunFailsItsPeersNamingIt) {
  std::map<std::string, std::unique_ptr<ChildProcess>> team;
  for (const std::string& p : kTeam)
    team[p] = start_process(kSim1, p, {"--rate", "2", "-q"});  // 10 s of wall time
  std::this_thread::sleep_for(3s);
  team["robot_2"]->signal(SIGKILL);
  const auto killed = std::chrono::steady_clock::now();
  ASSERT_EQ(team["robot_2"]->wait(5s), 128 + SIGKILL) << "robot_2 had ended before: " << err_of("robot_2");
  for (const std::string p : {"plant", "robot_1", "robot_3"}) {
    EXPECT_EQ(team[p]->wait(10s), 1) << p << ": " << err_of(p);
    const double after_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - killed).count();
    EXPECT_LT(after_s, 3.0) << p << " ended " << after_s << " s after the kill (lease 0.5 s)";
    // It saw robot_2 gone, or heard first from a peer that failed because it did.
    EXPECT_NE(err_of(p).find("process robot_2 is gone"), std::string::npos) << p << ": " << err_of(p);
  }
}

TEST(Lockstep, LaunchExitsNamingTheProcessThatWasKilled) {
  const std::string out = scratch_path("split", "launch_kill.out"),
                    err = scratch_path("split", "launch_kill.err");
  ChildProcess launch({cohort_binary(), "launch", kSim1, "--domain", domain(), "--rate", "2", "-q"}, out,
                      err);
  std::map<std::string, pid_t> children;
  for (int i = 0; i < 100 && children.size() < 4; ++i) {
    std::this_thread::sleep_for(50ms);
    children = processes_of(launch.pid());
  }
  ASSERT_EQ(children.size(), 4u) << read_file(err);
  std::this_thread::sleep_for(3s);
  ASSERT_EQ(kill(children.at("robot_2"), SIGKILL), 0);
  EXPECT_EQ(launch.wait(15s), 1) << read_file(err);
  const std::string text = read_file(err);
  EXPECT_NE(text.find("launch: robot_2 was killed by signal 9 (SIGKILL)"), std::string::npos) << text;
  EXPECT_NE(text.find("[plant] cohort: error: "), std::string::npos) << text;
  EXPECT_NE(text.find("process robot_2 is gone"), std::string::npos) << text;
  EXPECT_NE(text.find("launch: plant exited with status 1"), std::string::npos) << text;
  EXPECT_NE(text.find("launch: failed: robot_2 failed first"), std::string::npos) << text;
  EXPECT_TRUE(processes_with({"--domain", domain(), "--process"}).empty());
}

TEST(Lockstep, TheStartBarrierNamesTheProcessesNotSeen) {
  auto alone = start_process(kSim1, "robot_1", {"--peer-timeout", "1"});
  EXPECT_EQ(alone->wait(20s), 1) << err_of("robot_1");
  EXPECT_NE(
      err_of("robot_1").find("after 1 s, processes not seen: plant, robot_2, robot_3 (each runs `cohort run "
                             "GRAPH --process NAME` with the same graph, in DDS domain " +
                             domain()),
      std::string::npos)
      << err_of("robot_1");
}

TEST(Lockstep, ProcessesOfAnotherRunAreRefused) {
  std::map<std::string, std::unique_ptr<ChildProcess>> team;
  for (const std::string& p : kTeam)
    team[p] = start_process(kSim1, p, {"--peer-timeout", "10", "--seed", p == "plant" ? "2" : "1"});
  std::string all;
  for (const std::string& p : kTeam) {
    EXPECT_EQ(team[p]->wait(20s), 1) << p << ": " << err_of(p);
    all += err_of(p);
  }
  // The first to see a peer of another run says so; the others may hear first that it failed.
  EXPECT_NE(all.find("runs another graph, clock or seed than this one"), std::string::npos) << all;
}

TEST(Lockstep, LaunchSkipsAProcessThatRunsElsewhere) {
  auto elsewhere = start_process(kSim1, "robot_2", {"--duration", "2", "-q"});
  const CliResult rest =
      run_cohort("launch " + kSim1 + " --duration 2 --domain " + domain() + " --skip robot_2");
  EXPECT_EQ(rest.code, 0) << rest.err;
  EXPECT_NE(rest.err.find("launch: 3 processes (robot_1, robot_3, plant)"), std::string::npos) << rest.err;
  EXPECT_EQ(elsewhere->wait(20s), 0) << err_of("robot_2");
}

TEST(WallSplit, BothEndsOfAConnectionAskDdsForItsQos) {
  // The producer's process has no connection out of level.out (its consumer runs elsewhere): its
  // writer still offers what the connection asks for, so the consumer's reader is matched.
  const std::string graph = std::string(COHORT_SOURCE_DIR) + "/tests/dds/graphs/qos_split.yaml";
  const std::string dir = scratch_path("split", "qos");
  std::filesystem::create_directories(dir);
  const CliResult r = run_cohort("launch " + graph + " --domain " + domain() + " --record-dir " + dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err.find("none of its samples arrive"), std::string::npos) << r.err;
  const Channels scaled = read_channels({dir + "/scaler.mcap"});
  const std::vector<Recorded>& out = scaled.messages.at("doubled.out");
  ASSERT_GT(out.size(), 5u) << r.err;
  const MsgType* type = all_components().message_types().at(scaled.schema.at("doubled.out"));
  auto last = type->make_slot(type);
  ASSERT_TRUE(type->decode_cdr(out.back().data.data(), out.back().data.size(), last->data));
  EXPECT_EQ(static_cast<const msgs::Scalar*>(last->data)->value, 0.5);
}

TEST(SplitCli, CheckNamesTheProcessesAndTheTopicsBetweenThem) {
  const CliResult r = run_cohort("check " + kSim1);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("  4 processes: robot_1, robot_2, robot_3, plant; 10 topics read across processes"),
            std::string::npos)
      << r.out;
  const CliResult one =
      run_cohort("check " + std::string(COHORT_SOURCE_DIR) + "/graphs/examples/integrator.yaml");
  EXPECT_EQ(one.out.find("processes"), std::string::npos) << one.out;  // untagged: nothing to split
}

TEST(SplitCli, MistakesAreBadInput) {
  const CliResult unknown = run_cohort("run " + kSim1 + " --process robot_9");
  EXPECT_EQ(unknown.code, 2);
  EXPECT_NE(unknown.err.find("has no process 'robot_9'; its processes: robot_1, robot_2, robot_3, plant"),
            std::string::npos)
      << unknown.err;
  const CliResult both = run_cohort("run " + kSim1 + " --process plant --dds");
  EXPECT_EQ(both.code, 2);
  EXPECT_NE(both.err.find("--process carries its channels over DDS itself"), std::string::npos) << both.err;
  const CliResult restart = run_cohort("launch " + kSim1 + " --restart robot_2");
  EXPECT_EQ(restart.code, 2);
  EXPECT_NE(restart.err.find("a restarted process cannot rejoin a run whose state it lost"),
            std::string::npos)
      << restart.err;
  const CliResult restart_unknown =
      run_cohort("launch " + kSim1 + " --set clock.mode=wall --restart robot_9=2");
  EXPECT_EQ(restart_unknown.code, 2);
  EXPECT_NE(restart_unknown.err.find("has no process 'robot_9'"), std::string::npos) << restart_unknown.err;
  const CliResult skip_unknown = run_cohort("launch " + kSim1 + " --skip robot9");
  EXPECT_EQ(skip_unknown.code, 2);
  EXPECT_NE(skip_unknown.err.find("--skip robot9: "), std::string::npos) << skip_unknown.err;
}

}  // namespace
}  // namespace cohort::testing
