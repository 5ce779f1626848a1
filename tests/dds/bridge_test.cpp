// The DDS bridge end to end: real Cyclone, real `cohort run --dds` processes on loopback, each
// test in its own DDS domain (test_domain) so that parallel tests do not hear each other.
#include <gtest/gtest.h>
#include <signal.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "components/msgs/scalar.h"
#include "framework/dds/dds_reader.h"
#include "framework/dds/idl.h"
#include "framework/dds/participant.h"
#include "framework/dds/raw_writer.h"
#include "tests/dds/child_process.h"
#include "tests/dds/dds_peer.h"
#include "tests/support/cli_run.h"

namespace cohort::testing {
namespace {

using namespace std::chrono_literals;

const char* kProducer = R"(description: a ramp, published on DDS
clock: {mode: wall, step: 0.01, duration: DURATION}
components:
  - {name: source, type: constant, rate: 100, params: {value: 1.0}}
  - {name: position, type: integrator, rate: 100}
connections:
  - {from: source.out, to: position.in}
)";

const char* kConsumer = R"(description: reads CHANNEL from DDS
clock: {mode: wall, step: 0.01, duration: DURATION}
external: [CHANNEL]
components:
  - {name: probe, type: stamp_probe, rate: 100}
connections:
  - {from: CHANNEL, to: probe.in}
)";

const char* kDoubler = R"(description: doubles feed.out from DDS onto doubled.out
clock: {mode: wall, step: 0.01, duration: DURATION}
external: [feed.out]
components:
  - {name: doubled, type: gain, rate: 100, params: {k: 2.0}}
connections:
  - {from: feed.out, to: doubled.in}
)";

std::string replaced(std::string text, const std::string& what, const std::string& with) {
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + with.size()))
    text.replace(at, what.size(), with);
  return text;
}

/// Writes a graph file to the test's scratch space; returns its path.
std::string graph_file(const std::string& name, std::string text, const std::string& duration,
                       const std::string& channel = "") {
  text = replaced(replaced(std::move(text), "DURATION", duration), "CHANNEL", channel);
  const std::string path = scratch_path("dds", name + ".yaml");
  std::ofstream(path) << text;
  return path;
}

/// `cohort run GRAPH --dds --domain D [--trace TRACE]` as a child process.
std::unique_ptr<ChildProcess> start_cohort(const std::string& graph, const std::string& name,
                                           const std::string& trace = "") {
  std::vector<std::string> argv = {cohort_binary(), "run",      graph,
                                   "--dds",         "--domain", std::to_string(test_domain())};
  if (!trace.empty()) {
    argv.push_back("--trace");
    argv.push_back(trace);
  }
  return std::make_unique<ChildProcess>(argv, scratch_path("dds", name + ".out"),
                                        scratch_path("dds", name + ".err"));
}

std::string err_of(const std::string& name) {
  return read_file(scratch_path("dds", name + ".err"));
}

/// The numeric values of `topic` in a trace, in order (NaN, written null, left out).
std::vector<double> traced_values(const std::string& trace, const std::string& topic) {
  std::vector<double> values;
  std::ifstream in(trace);
  const std::string key = "\"topic\":\"" + topic + "\",\"msg\":{\"value\":";
  for (std::string line; std::getline(in, line);) {
    const std::size_t at = line.find(key);
    if (at == std::string::npos || line.compare(at + key.size(), 4, "null") == 0) continue;
    values.push_back(std::strtod(line.c_str() + at + key.size(), nullptr));
  }
  return values;
}

TEST(DdsBridge, AConsumerProcessReadsTheProducersTopic) {
  const std::string trace = scratch_path("dds", "consumer.jsonl");
  auto producer = start_cohort(graph_file("producer", kProducer, "4"), "producer");
  auto consumer = start_cohort(graph_file("consumer", kConsumer, "3", "position.out"), "consumer", trace);
  ASSERT_EQ(consumer->wait(20s), 0) << err_of("consumer");
  ASSERT_EQ(producer->wait(20s), 0) << err_of("producer");
  const std::vector<double> v = traced_values(trace, "probe.value");
  ASSERT_GE(v.size(), 100u) << err_of("consumer");  // 300 ticks, less the time to discover the producer
  for (std::size_t i = 1; i < v.size(); ++i) ASSERT_GE(v[i], v[i - 1]) << "at " << i;
  EXPECT_GT(v.back(), v.front() + 1.0);  // the integrator's ramp, live
  EXPECT_LE(v.back(), 4.1);
  EXPECT_NE(err_of("consumer").find("dds: position.out <- cohort/position/out: "), std::string::npos);
}

TEST(DdsBridge, ForeignGarbageIsCountedAndDroppedAndTheGraphRunsOn) {
  const std::string trace = scratch_path("dds", "garbage.jsonl");
  auto consumer = start_cohort(graph_file("garbage", kConsumer, "3", "feed.out"), "garbage", trace);
  dds::DdsParticipant p(test_options());
  dds::DdsRawWriter foreign(p, "cohort/feed/out", "cohort::msgs::Scalar", std::nullopt);
  ASSERT_TRUE(foreign.wait_matched(1, 10s)) << err_of("garbage");
  std::this_thread::sleep_for(300ms);  // the reader's side of the match
  // Counted by cohort: three that do not decode as a Scalar, two in encapsulations it refuses.
  // The last, in no encapsulation Cyclone knows, is dropped (and logged) by Cyclone itself.
  const std::vector<std::vector<std::uint8_t>> bad = {
      {0x00, 0x01, 0x00, 0x00},                                                  // the header alone
      {0x00, 0x01, 0x00, 0x00, 0x01, 0x02},                                      // a truncated double
      {0x00, 0x01, 0x00, 0x01, 0x9a, 0xbc, 0xde},                                // random, short
      {0x00, 0x00, 0x00, 0x00, 0x3f, 0xf0, 0, 0, 0, 0, 0, 0},                    // big endian
      {0x00, 0x07, 0x00, 0x00, 0, 0, 0, 0, 0, 0, 0xf0, 0x3f},                    // XCDR2
      {0x12, 0x34, 0x56, 0x78, 0x9a, 0xbc, 0xde, 0xf0, 0x11, 0x22, 0x33, 0x44},  // random
  };
  for (const auto& b : bad) {
    ASSERT_TRUE(foreign.write(b));
    std::this_thread::sleep_for(30ms);
  }
  for (int i = 0; i < 3; ++i) {
    ASSERT_TRUE(foreign.write(scalar_cdr(42.0)));
    std::this_thread::sleep_for(30ms);
  }
  ASSERT_EQ(consumer->wait(20s), 0) << err_of("garbage");
  const std::string err = err_of("garbage");
  EXPECT_NE(err.find("warning: dds: feed.out (cohort/feed/out): 5 samples dropped (3 did not decode, 2 had "
                     "another encapsulation, 0 came from a writer of another IDL)"),
            std::string::npos)
      << err;
  const std::vector<double> v = traced_values(trace, "probe.value");
  ASSERT_FALSE(v.empty()) << err;
  EXPECT_EQ(std::count(v.begin(), v.end(), 42.0),
            static_cast<std::ptrdiff_t>(v.size()));  // nothing else got in
}

TEST(DdsBridge, AWriterOfAnotherStructWithTheSameNameIsReportedAndItsSamplesDropped) {
  const std::string trace = scratch_path("dds", "mismatch.jsonl");
  auto consumer = start_cohort(graph_file("mismatch", kConsumer, "3", "feed.out"), "mismatch", trace);
  dds::DdsParticipant p(test_options());
  const std::uint64_t ours = dds::idl_hash(*msg_type<msgs::Scalar>());
  dds::DdsRawWriter other(p, "cohort/feed/out", "cohort::msgs::Scalar", ours ^ 1);
  dds::DdsRawWriter same(p, "cohort/feed/out", "cohort::msgs::Scalar", ours);
  ASSERT_TRUE(other.wait_matched(1, 10s)) << err_of("mismatch");
  ASSERT_TRUE(same.wait_matched(1, 10s)) << err_of("mismatch");
  std::this_thread::sleep_for(300ms);
  for (int i = 0; i < 3; ++i) {
    ASSERT_TRUE(other.write(scalar_cdr(7.0)));
    std::this_thread::sleep_for(30ms);
  }
  for (int i = 0; i < 3; ++i) {
    ASSERT_TRUE(same.write(scalar_cdr(8.0)));
    std::this_thread::sleep_for(30ms);
  }
  ASSERT_EQ(consumer->wait(20s), 0) << err_of("mismatch");
  const std::string err = err_of("mismatch");
  EXPECT_NE(err.find("a writer publishes cohort::msgs::Scalar with a different IDL"), std::string::npos)
      << err;
  EXPECT_NE(
      err.find("3 samples dropped (0 did not decode, 0 had another encapsulation, 3 came from a writer of "
               "another IDL)"),
      std::string::npos)
      << err;
  const std::vector<double> v = traced_values(trace, "probe.value");
  EXPECT_EQ(std::count(v.begin(), v.end(), 7.0), 0);
  ASSERT_FALSE(v.empty()) << err;
  EXPECT_EQ(v.back(), 8.0);
}

const char* kSplitDoubler = R"(description: a team of two processes fed by a DDS program outside it
clock: {mode: wall, step: 0.01, duration: 0}
external: [feed.out]
components:
  - {name: doubled, type: gain, rate: 100, process: robot, params: {k: 2.0}}
  - {name: quadrupled, type: gain, rate: 100, process: base, params: {k: 2.0}}
connections:
  - {from: feed.out, to: doubled.in}
  - {from: doubled.out, to: quadrupled.in}
)";

/// Builds tests/dds/idlc_peer.c in `dir` against what idlc makes of `cohort idl` (every message
/// type: idlc must accept them all), with a loopback Cyclone config beside it.
void build_idlc_peer(const std::string& dir) {
  std::filesystem::create_directories(dir);
  const CliResult idl = run_cohort("idl");
  ASSERT_EQ(idl.code, 0) << idl.err;
  std::ofstream(dir + "/cohort.idl") << idl.out;
  const std::string build = "cd '" + dir +
                            "' && idlc cohort.idl && cc -O1 -Wall -Werror -o peer '" COHORT_SOURCE_DIR
                            "/tests/dds/idlc_peer.c' cohort.c -I. -lddsc";
  ASSERT_EQ(std::system(build.c_str()), 0) << build;
  std::ofstream(dir + "/loopback.xml") << dds::loopback_config();
}

/// The peer writes 21 on cohort/feed/out until it reads 42 on cohort/doubled/out (at most 10 s).
std::unique_ptr<ChildProcess> start_idlc_peer(const std::string& dir) {
  return std::make_unique<ChildProcess>(
      std::vector<std::string>{dir + "/peer", std::to_string(test_domain()), "21", "10"}, dir + "/peer.out",
      dir + "/peer.err",
      std::vector<std::pair<std::string, std::string>>{
          {"CYCLONEDDS_URI", "file://" + dir + "/loopback.xml"}});
}

TEST(DdsBridge, AProgramBuiltByIdlcFromCohortIdlWritesAndReadsCohortTopics) {
  const std::string dir = scratch_path("dds", "idlc");
  build_idlc_peer(dir);
  auto doubler = start_cohort(graph_file("doubler", kDoubler, "0"), "doubler");
  auto peer = start_idlc_peer(dir);
  EXPECT_EQ(peer->wait(20s), 0) << read_file(dir + "/peer.err") << err_of("doubler");
  EXPECT_EQ(read_file(dir + "/peer.out"), "received 42\n");
  doubler->signal(SIGTERM);
  ASSERT_EQ(doubler->wait(10s), 0) << err_of("doubler");
  EXPECT_NE(err_of("doubler").find("dds: feed.out <- cohort/feed/out: "), std::string::npos)
      << err_of("doubler");
}

TEST(DdsBridge, AProgramBuiltByIdlcFeedsATeamSplitIntoProcessesAndReadsIt) {
  // `cohort run --process`: the idlc program writes the graph's external channel, which process
  // robot reads; it reads robot's doubled.out, which process base reads too.
  const std::string dir = scratch_path("dds", "idlc_split");
  build_idlc_peer(dir);
  const std::string graph = graph_file("split_doubler", kSplitDoubler, "0");
  const CliResult check = run_cohort("check " + graph + " --dds");
  EXPECT_EQ(check.code, 0) << check.out << check.err;
  ChildProcess launch(
      {cohort_binary(), "launch", graph, "--domain", std::to_string(test_domain()), "--record-dir", dir},
      dir + "/launch.out", dir + "/launch.err");
  auto peer = start_idlc_peer(dir);
  EXPECT_EQ(peer->wait(20s), 0) << read_file(dir + "/peer.err") << read_file(dir + "/launch.err");
  EXPECT_EQ(read_file(dir + "/peer.out"), "received 42\n");
  std::this_thread::sleep_for(300ms);  // base steps on robot's latest sample
  launch.signal(SIGINT);
  ASSERT_EQ(launch.wait(15s), 0) << read_file(dir + "/launch.err");
  // base's gain read what robot made of the peer's sample: 2 * 2 * 21.
  const CliResult exported = run_cohort("export " + dir + "/base.mcap --format csv --out " + dir + "/csv");
  ASSERT_EQ(exported.code, 0) << exported.err;
  const std::string csv = read_file(dir + "/csv/quadrupled.out.csv");
  EXPECT_NE(csv.find(",84\n"), std::string::npos) << csv.substr(0, 400);
}

TEST(DdsBridge, ASplitGraphReadingExternalChannelsNeedsTheWallClock) {
  std::string text = kSplitDoubler;
  text.replace(text.find("mode: wall"), 10, "mode: simulated");
  const CliResult r = run_cohort("run " + graph_file("lockstep_external", text, "1") +
                                 " --process robot --domain " + std::to_string(test_domain()));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(
      r.err.find("error: external channels (feed.out) of a graph split into processes are read from DDS on "
                 "the wall clock only"),
      std::string::npos)
      << r.err;
}

TEST(DdsBridge, AKilledWritersLivelinessEndsWithinTheLease) {
  auto producer = start_cohort(graph_file("lively", kProducer, "30"), "lively");
  dds::DdsParticipant p(test_options());
  dds::DdsReader reader(p);
  TypedSlot<msgs::Scalar> slot(msg_type<msgs::Scalar>());
  Inlet inlet{"position.out", &slot};
  reader.feed(inlet);
  const auto start = std::chrono::steady_clock::now();
  auto alive = [&] { return reader.stats().at(0).alive_writers; };
  while ((alive() == 0 || slot.seq == 0) && std::chrono::steady_clock::now() - start < 10s) {
    reader.wait(100ms);
    reader.advance_to(1);
  }
  ASSERT_EQ(alive(), 1u) << err_of("lively");
  ASSERT_GT(slot.seq, 0u);
  EXPECT_GT(slot.value.value, 0.0);
  EXPECT_EQ(slot.stamp_ns, 1);

  producer->signal(SIGKILL);
  const auto killed = std::chrono::steady_clock::now();
  while (alive() != 0 && std::chrono::steady_clock::now() - killed < 5s) std::this_thread::sleep_for(5ms);
  const double gone_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - killed).count();
  EXPECT_EQ(alive(), 0u);
  EXPECT_LT(gone_s, 1.5) << "lease 0.5 s";
  std::printf("writer seen gone %.0f ms after SIGKILL (lease 500 ms)\n", gone_s * 1e3);
}

TEST(DdsCli, MistakesAreBadInput) {
  const CliResult idl = run_cohort("idl cohort::msgs::Scalr");
  EXPECT_EQ(idl.code, 2);
  EXPECT_NE(idl.err.find("did you mean 'cohort::msgs::Scalar'?"), std::string::npos) << idl.err;
  const std::string producer = graph_file("cli_producer", kProducer, "1");
  const CliResult no_dds = run_cohort("run " + producer + " --domain 3");
  EXPECT_EQ(no_dds.code, 2);
  EXPECT_NE(no_dds.err.find("--dds"), std::string::npos) << no_dds.err;
  const std::string unfed = graph_file("cli_unfed",
                                       "clock: {mode: wall, duration: 1}\nexternal: [nobody.out]\n"
                                       "components:\n  - {name: source, type: constant}\n",
                                       "1");
  const CliResult unconnected =
      run_cohort("run " + unfed + " --dds --domain " + std::to_string(test_domain()));
  EXPECT_EQ(unconnected.code, 2);
  EXPECT_NE(unconnected.err.find("takes its type from the inputs it feeds"), std::string::npos)
      << unconnected.err;
}

}  // namespace
}  // namespace cohort::testing
