// `cohort replay FILE --graph G` end to end: a graph of downstream components fed from a
// recording publishes exactly what the recorded run published (Sim 1: the three estimators and
// NMPFCs; the integrator example), byte-identical output files at --rate 0, a changed parameter
// changes the outputs, the time window and --topics, pacing at --rate 1, and every bad input
// (missing channel, type mismatch, unknown producer, no recording) with its file:line:column.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <vector>

#include "framework/record/mcap_reader.h"
#include "tests/replay/replay_fixture.h"

using namespace cohort::replay_testing;

namespace {

struct Sample {
  std::uint64_t log_time = 0;
  std::vector<std::uint8_t> bytes;  // CDR
  bool operator==(const Sample& o) const { return log_time == o.log_time && bytes == o.bytes; }
  bool operator!=(const Sample& o) const { return !(*this == o); }
};
// Short, for failure messages: the time and the size.
void PrintTo(const Sample& s, std::ostream* os) {
  *os << "{t=" << s.log_time << " ns, " << s.bytes.size() << " bytes}";
}

// The count printed for `topic` in a replay summary, or -1.
long long printed_count(const std::string& out, const std::string& topic) {
  std::smatch m;
  const std::regex re("(^|\n)" + std::regex_replace(topic, std::regex("\\."), "\\.") + " +([0-9]+) messages");
  return std::regex_search(out, m, re) ? std::stoll(m[2]) : -1;
}
using Channels = std::map<std::string, std::vector<Sample>>;

Channels read_all(const std::string& file) {
  cohort::record::McapReader r;
  EXPECT_TRUE(r.open(file)) << r.error();
  Channels out;
  for (const auto& [id, ch] : r.channels()) out[ch.topic];
  auto cursor = r.messages();
  while (const cohort::record::Message* m = cursor.next())
    out[r.channels().at(m->channel_id).topic].push_back({m->log_time, {m->data, m->data + m->size}});
  return out;
}

std::string file_bytes(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

std::string write_file(const std::string& name, const std::string& text) {
  const std::string path = scratch(name);
  std::ofstream(path) << text;
  return path;
}

double wall_seconds(const std::string& out) {
  std::smatch m;
  return std::regex_search(out, m, std::regex("in ([0-9.]+) s wall")) ? std::stod(m[1]) : -1;
}

const std::string kExample = "graphs/examples/replay_estimators.yaml";

class ReplayGraphSim1 : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    file_ = new std::string(scratch("sim1_source.mcap"));
    record_graph("graphs/paper/sim1_convergence.yaml", *file_, {}, 1.0);
  }
  static void TearDownTestSuite() {
    std::filesystem::remove(*file_);
    delete file_;
  }
  static std::string* file_;
};
std::string* ReplayGraphSim1::file_ = nullptr;

TEST_F(ReplayGraphSim1, DownstreamComponentsRepublishTheRecordedMessages) {
  const std::string out = scratch("sim1_downstream.mcap"), again = scratch("sim1_downstream_2.mcap");
  const auto r = run_cohort("replay " + *file_ + " --graph " + kExample + " --rate 0 --record " + out);
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  // Every message of the five fed channels went in: 1 s of a 100 Hz plant, 25 Hz cameras, the
  // obstacles at 0 s and 1 s.
  EXPECT_EQ(printed_count(r.out, "plant.states"), 101) << r.out;
  EXPECT_EQ(printed_count(r.out, "plant.obstacles"), 2) << r.out;
  EXPECT_EQ(printed_count(r.out, "vision_2.observation"), 26) << r.out;
  EXPECT_NE(r.out.find("fed 181 messages on 5 channels into " + kExample +
                       ": 0.000000 .. 1.000000 s simulated, "
                       "1001 ticks"),
            std::string::npos)
      << r.out;
  const Channels original = read_all(*file_), replayed = read_all(out);
  ASSERT_EQ(replayed.size(), 12u);  // target + merged of 3 estimators, cmd + plan of 3 NMPFCs
  for (const auto& [topic, samples] : replayed) {
    ASSERT_TRUE(original.count(topic)) << topic;
    EXPECT_GT(samples.size(), 10u) << topic;
    EXPECT_EQ(samples, original.at(topic)) << topic << " differs from the recorded run";
  }
  // Deterministic: the same recording, graph and seed give the same file, byte for byte.
  const auto r2 = run_cohort("replay " + *file_ + " --graph " + kExample + " --rate 0 -q --record " + again);
  ASSERT_EQ(r2.code, 0) << r2.err;
  EXPECT_EQ(file_bytes(out), file_bytes(again));
  EXPECT_GT(file_bytes(out).size(), 1000u);
  std::filesystem::remove(out);
  std::filesystem::remove(again);
}

TEST_F(ReplayGraphSim1, AChangedParameterChangesOnlyWhatDependsOnIt) {
  const std::string out = scratch("sim1_dval.mcap");
  const auto r = run_cohort("replay " + *file_ + " --graph " + kExample +
                            " --rate 0 -q --set nmpfc_1.d_val=2.0 --record " + out);
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  const Channels original = read_all(*file_), replayed = read_all(out);
  // Robot 1 keeps 2 m from the ball instead of the default: its very first command differs.
  ASSERT_FALSE(replayed.at("nmpfc_1.cmd").empty());
  EXPECT_EQ(replayed.at("nmpfc_1.cmd").size(), original.at("nmpfc_1.cmd").size());
  EXPECT_EQ(replayed.at("nmpfc_1.cmd")[0].log_time, 0u);
  EXPECT_NE(replayed.at("nmpfc_1.cmd")[0].bytes, original.at("nmpfc_1.cmd")[0].bytes);
  // The others read the recorded plant, not robot 1's new commands: unchanged.
  for (const char* t : {"nmpfc_2.cmd", "nmpfc_3.cmd", "estimator_1.target", "estimator_3.merged"})
    EXPECT_EQ(replayed.at(t), original.at(t)) << t;
  std::filesystem::remove(out);
}

TEST_F(ReplayGraphSim1, CheckWithTheRecordingAndRunWithoutIt) {
  const auto ok = run_cohort("check " + kExample + " --recording " + *file_);
  EXPECT_EQ(ok.code, 0) << ok.err;
  EXPECT_EQ(ok.out, kExample +
                        ": ok (6 components, 3 connections, 1 file, 5 external channels, 18 external "
                        "connections)\n");
  const std::string needs =
      kExample +
      ":14:1: error: this graph reads external channels (plant.states, plant.obstacles, "
      "vision_1.observation, vision_2.observation, vision_3.observation) and runs only where "
      "something provides them, such as a recording: cohort replay FILE --graph " +
      kExample + " (check it with cohort check " + kExample + " --recording FILE)\n";
  for (const char* cmd : {"run ", "check "}) {
    const auto r = run_cohort(cmd + kExample);
    EXPECT_EQ(r.code, 2) << cmd;
    EXPECT_EQ(r.err, needs + kExample + ": 1 error\n") << cmd;
  }
}

TEST_F(ReplayGraphSim1, GraphDrawsTheRecordedProducersDashed) {
  const auto g = run_cohort("graph " + kExample + " --recording " + *file_);
  ASSERT_EQ(g.code, 0) << g.err;
  EXPECT_NE(g.out.find("\"plant\" [label=\"plant\\n(external)\", style=dashed, shape=ellipse];"),
            std::string::npos)
      << g.out;
  EXPECT_NE(g.out.find("\"vision_2\" -> \"estimator_1\" [style=dashed, label=\"observation -> mates\"];"),
            std::string::npos)
      << g.out;
  EXPECT_NE(g.out.find("\"estimator_1\" -> \"nmpfc_1\" [label=\"target -> target\"];"), std::string::npos)
      << g.out;
  const auto without = run_cohort("graph " + kExample);
  EXPECT_EQ(without.code, 2);
}

TEST_F(ReplayGraphSim1, BadRecordedInputsNameWhereAndWhat) {
  const std::string g = write_file("bad_external.yaml",
                                   "external:\n"
                                   "  - plant.states\n"
                                   "  - plant.state\n"
                                   "  - vision_1.observation\n"
                                   "  - estimator_1.merged\n"
                                   "components:\n"
                                   "  - {name: estimator_1, type: estimator, params: {id: 1}}\n"
                                   "connections:\n"
                                   "  - {from: vision_1.observation, to: estimator_1.own}\n"
                                   "  - {from: plant.states, to: estimator_1.mates}\n"
                                   "  - {from: plantt.states, to: estimator_1.team}\n"
                                   "  - {from: vision_9.observation, to: estimator_1.mates}\n");
  const auto r = run_cohort("check " + g + " --recording " + *file_);
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err,
            g + ":3:5: error: the recording " + *file_ +
                " has no channel 'plant.state' (did you mean 'plant.states'?)\n" + g +
                ":5:5: error: 'estimator_1' is a component of this graph; an external channel comes from a "
                "producer the graph does not declare (connect estimator_1.merged directly)\n" +
                g +
                ":10:30: error: type mismatch: plant.states (external) carries cohort::msgs::TeamStates "
                "but estimator_1.mates takes cohort::msgs::Observation\n" +
                g +
                ":11:12: error: no component named 'plantt' and no external channel 'plantt.states' (did "
                "you mean 'plant.states'?); a channel provided from outside must be listed under "
                "'external'\n" +
                g +
                ":12:12: error: no component named 'vision_9' and no external channel "
                "'vision_9.observation' (did you mean 'vision_1.observation'?); a channel provided from "
                "outside must be listed under 'external'\n" +
                g + ": 5 errors\n");
  // The same through cohort replay, which runs nothing.
  const auto rp = run_cohort("replay " + *file_ + " --graph " + g + " --rate 0");
  EXPECT_EQ(rp.code, 2);
  EXPECT_EQ(rp.err, r.err);
  EXPECT_EQ(rp.out, "");
  std::filesystem::remove(g);
}

TEST_F(ReplayGraphSim1, RefusedCombinations) {
  const auto loop = run_cohort("replay " + *file_ + " --graph " + kExample + " --loop");
  EXPECT_EQ(loop.code, 2);
  EXPECT_EQ(loop.err,
            "cohort replay: error: --loop cannot feed a graph: its state does not rewind with the recording; "
            "replay again instead\n");
  const auto plain = run_cohort("replay " + *file_ + " --graph graphs/examples/integrator.yaml --rate 0");
  EXPECT_EQ(plain.code, 2);
  EXPECT_EQ(
      plain.err,
      "cohort replay: error: graphs/examples/integrator.yaml lists no channels under 'external:', so the "
      "recording feeds nothing; run it with cohort run\n");
  const auto record_only = run_cohort("replay " + *file_ + " --record /tmp/x.mcap");
  EXPECT_EQ(record_only.code, 2);
  EXPECT_EQ(record_only.err, "cohort replay: error: --set, --seed, --duration and --record need --graph\n");
  const std::string inc = write_file("included_external.yaml", "external: [a.b]\ncomponents: []\n");
  const std::string top = write_file("includes_external.yaml", "include: [" + inc + "]\ncomponents: []\n");
  const auto nested = run_cohort("check " + top + " --recording " + *file_);
  EXPECT_EQ(nested.code, 2);
  EXPECT_NE(nested.err.find(inc + ":1:1: error: 'external' may only be set in the top-level graph file"),
            std::string::npos)
      << nested.err;
  std::filesystem::remove(inc);
  std::filesystem::remove(top);
}

// The integrator example: position integrates total.out, scaled = 2 * position.
class ReplayGraphIntegrator : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    file_ = new std::string(scratch("integrator_source.mcap"));
    record_graph("graphs/examples/integrator.yaml", *file_);  // 5 s
    graph_ = new std::string(write_file("integrator_downstream.yaml",
                                        "clock: {step: 0.001, seed: 7}\n"
                                        "external: [total.out, rate.out]\n"
                                        "components:\n"
                                        "  - {name: position, type: integrator, rate: 100}\n"
                                        "  - {name: scaled, type: gain, rate: 10, params: {k: 2.0}}\n"
                                        "  - {name: rate_copy, type: gain, rate: 100, params: {k: 1.0}}\n"
                                        "connections:\n"
                                        "  - {from: total.out, to: position.in}\n"
                                        "  - {from: position.out, to: scaled.in}\n"
                                        "  - {from: rate.out, to: rate_copy.in}\n"));
  }
  static void TearDownTestSuite() {
    std::filesystem::remove(*file_);
    std::filesystem::remove(*graph_);
    delete file_;
    delete graph_;
  }
  static std::string *file_, *graph_;
};
std::string* ReplayGraphIntegrator::file_ = nullptr;
std::string* ReplayGraphIntegrator::graph_ = nullptr;

TEST_F(ReplayGraphIntegrator, OutputsEqualTheRecordedOnes) {
  const std::string out = scratch("integrator_downstream.mcap");
  const auto r = run_cohort("replay " + *file_ + " --graph " + *graph_ + " --rate 0 -q --record " + out);
  ASSERT_EQ(r.code, 0) << r.err;
  const Channels original = read_all(*file_), replayed = read_all(out);
  EXPECT_EQ(replayed.at("position.out").size(), 501u);  // 100 Hz from 0 to 5 s
  EXPECT_EQ(replayed.at("position.out"), original.at("position.out"));
  EXPECT_EQ(replayed.at("scaled.out"), original.at("scaled.out"));
  // rate_copy republishes rate.out unchanged (gain 1), so it carries the recorded bytes.
  std::vector<Sample> copy = replayed.at("rate_copy.out");
  EXPECT_EQ(copy, original.at("rate.out"));
  std::filesystem::remove(out);
}

TEST_F(ReplayGraphIntegrator, StartEndAndDurationChooseTheWindow) {
  const std::string out = scratch("integrator_window.mcap");
  const auto r = run_cohort("replay " + *file_ + " --graph " + *graph_ +
                            " --rate 0 -q --start 2 --end 3 --record " + out);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find(": 2.000000 .. 3.000000 s simulated, 1001 ticks"), std::string::npos) << r.out;
  // 100 Hz from 2 s to 3 s inclusive, plus the sample of 1.99 s held at the start.
  EXPECT_EQ(printed_count(r.out, "total.out"), 102) << r.out;
  const Channels original = read_all(*file_), replayed = read_all(out);
  // The graph's clock starts at 2 s and keeps the recorded phase: scaled (10 Hz) at 2.0 .. 3.0 s.
  ASSERT_EQ(replayed.at("scaled.out").size(), 11u);
  EXPECT_EQ(replayed.at("scaled.out").front().log_time, 2000000000u);
  EXPECT_EQ(replayed.at("scaled.out").back().log_time, 3000000000u);
  // The relay sees the recorded samples of its window, stamp for stamp.
  const auto& rate = original.at("rate.out");
  std::vector<Sample> window;
  for (const auto& s : rate)
    if (s.log_time >= 2000000000u && s.log_time <= 3000000000u) window.push_back(s);
  EXPECT_EQ(replayed.at("rate_copy.out"), window);
  // The integrator starts from 0 at 2 s, so its outputs differ from the recorded run's there.
  EXPECT_NE(replayed.at("position.out").back(), original.at("position.out")[300]);
  const auto d =
      run_cohort("replay " + *file_ + " --graph " + *graph_ + " --rate 0 -q --start 1 --duration 0.5");
  EXPECT_EQ(d.code, 0) << d.err;
  EXPECT_NE(d.out.find(": 1.000000 .. 1.500000 s simulated, 501 ticks"), std::string::npos) << d.out;
  const auto late = run_cohort("replay " + *file_ + " --graph " + *graph_ + " --rate 0 --start 6");
  EXPECT_EQ(late.code, 2);
  EXPECT_EQ(late.err, "cohort replay: error: --start 6 s is after the end of " + *file_ + " (5.000000 s)\n");
  std::filesystem::remove(out);
}

TEST_F(ReplayGraphIntegrator, TopicsLeaveAChannelOutAndItsInputsReadNothing) {
  const std::string out = scratch("integrator_topics.mcap");
  const auto r =
      run_cohort("replay " + *file_ + " --graph " + *graph_ + " --rate 0 --topics 'rate.*' --record " + out);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("note: left out by --topics, not fed (their inputs read nothing): total.out\n"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(r.out.find("total.out"), std::string::npos) << r.out;
  const Channels original = read_all(*file_), replayed = read_all(out);
  EXPECT_EQ(replayed.at("rate_copy.out"), original.at("rate.out"));
  // position integrates nothing: it stays at its initial 0, unlike the recorded run.
  ASSERT_EQ(replayed.at("position.out").size(), 501u);
  EXPECT_EQ(replayed.at("position.out").back().bytes, replayed.at("position.out").front().bytes);
  EXPECT_NE(replayed.at("position.out").back(), original.at("position.out").back());
  const auto none = run_cohort("replay " + *file_ + " --graph " + *graph_ + " --rate 0 --topics 'plant.*'");
  EXPECT_EQ(none.code, 2);
  EXPECT_EQ(none.err,
            "cohort replay: error: --topics 'plant.*' matches none of the channels " + *graph_ + " reads\n");
  std::filesystem::remove(out);
}

TEST_F(ReplayGraphIntegrator, RateOnePacesTheRecordedTime) {
  // One second of the recording at the recorded pace takes about one second of wall time; the
  // same at --rate 0 takes a small fraction of it, and at rate 4 about a quarter.
  const auto t0 = std::chrono::steady_clock::now();
  const auto paced = run_cohort("replay " + *file_ + " --graph " + *graph_ + " --rate 1 -q --end 1");
  const double process_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_EQ(paced.code, 0) << paced.err;
  const double w1 = wall_seconds(paced.out);
  EXPECT_GE(w1, 0.99) << paced.out;
  EXPECT_LT(w1, 2.5) << paced.out;  // upper bounds are loose: the suite also runs on loaded machines
  EXPECT_GE(process_s, 1.0);        // the whole command, measured from outside
  EXPECT_LT(process_s, 8.0);
  const auto fast = run_cohort("replay " + *file_ + " --graph " + *graph_ + " --rate 4 -q --end 1");
  const double w4 = wall_seconds(fast.out);
  EXPECT_GE(w4, 0.245) << fast.out;
  EXPECT_LT(w4, 1.0) << fast.out;
  const auto free = run_cohort("replay " + *file_ + " --graph " + *graph_ + " --rate 0 -q --end 1");
  EXPECT_LT(wall_seconds(free.out), 0.9) << free.out;  // not paced: under the 0.99 s of rate 1
}

}  // namespace
