// `cohort record` on the network, run announcements and the `qos:` key of connections, end to
// end: real Cyclone, real `cohort` processes on loopback, each test in its own DDS domain.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <fstream>
#include <map>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "components/msgs/scalar.h"
#include "framework/dds/idl.h"
#include "framework/dds/participant.h"
#include "framework/dds/raw_writer.h"
#include "framework/dds/run_announcement.h"
#include "framework/record/mcap_reader.h"
#include "framework/record/run_metadata.h"
#include "tests/dds/child_process.h"
#include "tests/dds/dds_peer.h"
#include "tests/support/cli_run.h"

namespace cohort::testing {
namespace {

using namespace std::chrono_literals;

/// Four topics, one of them random: the producer a recorder on the network listens to.
const char* kProducer = R"(description: a noisy ramp, published on DDS
clock: {mode: wall, step: 0.01, duration: 3}
components:
  - {name: source, type: constant, rate: 100, params: {value: 1.0}}
  - {name: jitter, type: noise, rate: 50}
  - {name: total, type: sum, rate: 100}
  - {name: position, type: integrator, rate: 100}
connections:
  - {from: source.out, to: total.in}
  - {from: jitter.out, to: total.in}
  - {from: total.out, to: position.in}
)";

/// Publishes `value` once, at t = 0 (its period outlasts the run), on a connection of kind QOS.
const char* kOnce = R"(description: one sample at the start
clock: {mode: wall, step: 0.01, duration: 6}
components:
  - {name: once, type: constant, rate: 0.125, params: {value: 42.0}}
  - {name: copy, type: gain, rate: 100}
connections:
  - {from: once.out, to: copy.in, qos: QOS}
)";

/// Reads once.out from DDS on a connection of kind QOS.
const char* kLateJoiner = R"(description: joins after once.out was published
clock: {mode: wall, step: 0.01, duration: 3}
external: [once.out]
components:
  - {name: probe, type: stamp_probe, rate: 100}
connections:
  - {from: once.out, to: probe.in, qos: QOS}
)";

std::string path_of(const std::string& name) {
  return scratch_path("dds_record", name);
}

std::string graph_file(const std::string& name, std::string text, const std::string& qos = "") {
  for (std::size_t at = text.find("QOS"); at != std::string::npos; at = text.find("QOS", at))
    text.replace(at, 3, qos);
  const std::string path = path_of(name + ".yaml");
  std::ofstream(path) << text;
  return path;
}

/// `cohort ARGS... --domain D` as a child process, its output in NAME.out and NAME.err.
std::unique_ptr<ChildProcess> start(const std::string& name, std::vector<std::string> args) {
  args.insert(args.begin(), cohort_binary());
  args.push_back("--domain");
  args.push_back(std::to_string(test_domain()));
  return std::make_unique<ChildProcess>(args, path_of(name + ".out"), path_of(name + ".err"));
}

std::string err_of(const std::string& name) {
  return read_file(path_of(name + ".err"));
}

/// A recorder on the domain, given time to join it before anything is published.
std::unique_ptr<ChildProcess> start_recorder(const std::string& name, const std::string& file) {
  auto rec = start(name, {"record", file});
  std::this_thread::sleep_for(1s);
  return rec;
}

/// What a recording holds, decoded: per channel its schema and its messages by log time.
struct Recorded {
  std::map<std::string, std::pair<std::string, std::string>> schemas;    // channel -> (name, IDL)
  std::map<std::string, std::map<std::uint64_t, std::string>> messages;  // channel -> log time -> JSON
  std::map<std::string, std::string> run;                                // cohort.run entries
  std::string issues;
};

Recorded read_recording(const std::string& path) {
  Recorded r;
  record::McapReader reader;
  EXPECT_TRUE(reader.open(path)) << reader.error();
  r.issues = reader.issues_text();
  for (const auto& [id, c] : reader.channels()) {
    const record::Schema& s = reader.schemas().at(c.schema_id);
    r.schemas[c.topic] = {s.name, s.data};
  }
  const MsgType* scalar = msg_type<msgs::Scalar>();
  msgs::Scalar v;
  auto cursor = reader.messages();
  while (const record::Message* m = cursor.next()) {
    const std::string& topic = reader.channels().at(m->channel_id).topic;
    std::string json = "undecodable";
    if (scalar->decode_cdr(m->data, m->size, &v)) {
      json.clear();
      scalar->to_json(&v, json);
    }
    EXPECT_EQ(r.messages[topic].count(m->log_time), 0u) << topic << " at " << m->log_time;
    r.messages[topic][m->log_time] = json;
  }
  if (const record::Metadata* run = reader.find_metadata(record::kRunMetadataName)) r.run = run->entries;
  return r;
}

TEST(DdsRecord, RecordsWhatTheProducersOwnRecordingHolds) {
  const std::string net = path_of("net.mcap"), own = path_of("own.mcap");
  auto rec = start_recorder("net", net);
  const std::string graph = graph_file("producer", kProducer);
  auto producer = start("producer", {"run", graph, "--dds", "--record", own});
  ASSERT_EQ(producer->wait(20s), 0) << err_of("producer");
  std::this_thread::sleep_for(300ms);  // the last samples on their way
  rec->signal(SIGINT);
  ASSERT_EQ(rec->wait(10s), 0) << err_of("net");

  const Recorded a = read_recording(own), b = read_recording(net);
  EXPECT_EQ(b.issues, "");
  EXPECT_EQ(a.schemas, b.schemas);  // the same channels, schema names and IDL
  ASSERT_EQ(b.schemas.size(), 4u);
  for (const auto& [channel, theirs] : a.messages) {
    const auto& ours = b.messages.at(channel);
    ASSERT_FALSE(ours.empty()) << channel;
    // Everything published after the recorder matched the producer's writer, nothing else,
    // at the producer's stamps, with the producer's values.
    const auto from = theirs.find(ours.begin()->first);
    ASSERT_NE(from, theirs.end()) << channel << ": a message at a stamp the producer did not record";
    const std::map<std::uint64_t, std::string> since(from, theirs.end());
    EXPECT_EQ(since, ours) << channel;
    EXPECT_LE(ours.begin()->first, 2'000'000'000u) << channel << ": matched late";
  }
  EXPECT_EQ(b.run.at("graph"), read_file(graph));  // the announced run
  EXPECT_EQ(b.run.at("graph_path"), graph);
  EXPECT_EQ(b.run.at("seed"), "1");
  EXPECT_EQ(b.run, a.run);
  const std::string err = err_of("net");
  EXPECT_NE(err.find("record: a process running the whole graph announced its run of " + graph),
            std::string::npos)
      << err;
  EXPECT_EQ(err.find("warning"), std::string::npos) << err;
  const CliResult info = run_cohort("info " + net);  // the file is finished: read without warnings
  EXPECT_EQ(info.code, 0) << info.err;
  EXPECT_EQ(info.err, "");
  EXPECT_NE(info.out.find("cohort.run"), std::string::npos) << info.out;
}

TEST(DdsRecord, BadSamplesAreCountedAndDroppedAndTheRecorderRunsOn) {
  const std::string net = path_of("garbage.mcap");
  auto rec = start_recorder("garbage", net);
  dds::DdsParticipant p(test_options());
  dds::DdsRawWriter foreign(p, "cohort/feed/out", "cohort::msgs::Scalar", std::nullopt);
  const std::uint64_t ours = dds::idl_hash(*msg_type<msgs::Scalar>());
  dds::DdsRawWriter other(p, "cohort/feed/out", "cohort::msgs::Scalar", ours ^ 1);
  dds::DdsRawWriter unknown(p, "cohort/strange/out", "cohort::msgs::Nothing", std::nullopt);
  ASSERT_TRUE(foreign.wait_matched(1, 10s)) << err_of("garbage");
  ASSERT_TRUE(other.wait_matched(1, 10s)) << err_of("garbage");
  std::this_thread::sleep_for(300ms);  // the reader's side of the match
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
    std::this_thread::sleep_for(10ms);  // best effort: no burst that a busy machine could lose
  }
  for (int i = 0; i < 2; ++i) {
    ASSERT_TRUE(other.write(scalar_cdr(7.0)));
    std::this_thread::sleep_for(10ms);
  }
  for (int i = 0; i < 3; ++i) {
    ASSERT_TRUE(foreign.write(scalar_cdr(42.0 + i)));
    std::this_thread::sleep_for(20ms);
  }
  ASSERT_TRUE(unknown.write(scalar_cdr(1.0)));
  std::this_thread::sleep_for(300ms);
  rec->signal(SIGINT);
  ASSERT_EQ(rec->wait(10s), 0) << err_of("garbage");

  const std::string err = err_of("garbage");
  EXPECT_NE(
      err.find("warning: record: feed.out (cohort/feed/out): 7 samples dropped (3 did not decode, 2 had "
               "another encapsulation, 2 came from a writer of another IDL, 0 overflowed the reader, 0 the "
               "file's queue)"),
      std::string::npos)
      << err;
  EXPECT_NE(err.find("a writer publishes cohort::msgs::Scalar with a different IDL"), std::string::npos)
      << err;
  EXPECT_NE(err.find("warning: record: DDS topic cohort/strange/out carries cohort::msgs::Nothing, which no "
                     "registered component reads or writes; it is not recorded"),
            std::string::npos)
      << err;
  EXPECT_NE(err.find("no cohort process announced its run"), std::string::npos) << err;
  const Recorded r = read_recording(net);
  EXPECT_EQ(r.issues, "");
  ASSERT_EQ(r.messages.size(), 1u);
  std::vector<std::string> values;
  for (const auto& [t, json] : r.messages.at("feed.out")) values.push_back(json);
  EXPECT_EQ(values, (std::vector<std::string>{"{\"value\":42}", "{\"value\":43}", "{\"value\":44}"}));
  const CliResult info = run_cohort("info " + net);
  EXPECT_EQ(info.code, 0) << info.err;
  EXPECT_EQ(info.err, "");
}

TEST(DdsQos, AnEventTopicReachesALateJoinerAndAStateTopicDoesNot) {
  for (const std::string qos : {"event", "state"}) {
    auto producer = start("once_" + qos, {"run", graph_file("once_" + qos, kOnce, qos), "--dds"});
    std::this_thread::sleep_for(1500ms);  // once.out was published at t = 0, before anyone listened
    const std::string trace = path_of("late_" + qos + ".jsonl");
    auto late =
        start("late_" + qos, {"run", graph_file("late_" + qos, kLateJoiner, qos), "--dds", "--trace", trace});
    // A recorder joining late gets the event too, at the producer's stamp (log time 0).
    const std::string net = path_of("late_" + qos + ".mcap");
    auto rec = start("rec_" + qos, {"record", net, "--duration", "2"});
    ASSERT_EQ(late->wait(20s), 0) << err_of("late_" + qos);
    ASSERT_EQ(rec->wait(20s), 0) << err_of("rec_" + qos);
    producer->signal(SIGTERM);
    ASSERT_EQ(producer->wait(10s), 0) << err_of("once_" + qos);
    const std::string seen = read_file(trace);
    const Recorded r = read_recording(net);
    if (qos == "event") {
      EXPECT_NE(seen.find("\"topic\":\"probe.value\",\"msg\":{\"value\":42}"), std::string::npos) << seen;
      ASSERT_EQ(r.messages.count("once.out"), 1u) << err_of("rec_" + qos);
      const std::map<std::uint64_t, std::string> at_zero = {{0, "{\"value\":42}"}};
      EXPECT_EQ(r.messages.at("once.out"), at_zero);
    } else {
      EXPECT_EQ(seen.find("\"msg\":{\"value\":42}"), std::string::npos) << seen;
      EXPECT_EQ(r.messages.count("once.out"), 0u);
    }
  }
}

TEST(DdsQos, ARecorderJoiningLateGetsTheEventsAlreadyMade) {
  // Two a second from t = 0; the recorder joins at about 1.7 s.
  std::string text = kOnce;
  text.replace(text.find("rate: 0.125"), 11, "rate: 2");
  auto producer = start("events", {"run", graph_file("events", text, "event"), "--dds"});
  std::this_thread::sleep_for(1700ms);
  const std::string net = path_of("events.mcap");
  auto rec = start("rec_events", {"record", net, "--duration", "2"});
  ASSERT_EQ(rec->wait(20s), 0) << err_of("rec_events");
  producer->signal(SIGTERM);
  ASSERT_EQ(producer->wait(10s), 0) << err_of("events");
  const Recorded r = read_recording(net);
  ASSERT_EQ(r.messages.count("once.out"), 1u) << err_of("rec_events");
  // Made before it joined: at 0, 0.5 and 1 s (a tick or two later on a busy machine, whose
  // wall clock skips the ticks it is late for).
  const auto& got = r.messages.at("once.out");
  std::vector<std::uint64_t> before;
  for (const auto& [t, json] : got)
    if (t < 1'200'000'000u) before.push_back(t);
  ASSERT_EQ(before.size(), 3u) << err_of("rec_events");
  EXPECT_EQ(before[0], 0u);
}

TEST(DdsQos, AReaderAskingMoreThanTheWriterOffersIsWarned) {
  auto producer = start("weak", {"run", graph_file("weak", kOnce, "state"), "--dds"});
  auto late = start("strong", {"run", graph_file("strong", kLateJoiner, "event"), "--dds"});
  ASSERT_EQ(late->wait(20s), 0) << err_of("strong");
  producer->signal(SIGTERM);
  producer->wait(10s);
  EXPECT_NE(
      err_of("strong").find("warning: DDS topic cohort/once/out: a writer offers less than this reader asks "
                            "(reliable, transient-local)"),
      std::string::npos)
      << err_of("strong");
}

TEST(DdsQos, ABadValueIsAnErrorAtItsPlace) {
  const CliResult r = run_cohort("check " COHORT_SOURCE_DIR "/tests/graphs/bad/bad_qos.yaml");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(
      r.err.find("bad_qos.yaml:6:34: error: qos expects a kind of delivery, one of: state, reliable_state, "
                 "latched, event; got 'reliable'"),
      std::string::npos)
      << r.err;
}

TEST(DdsAnnouncement, ALateListenerGetsEveryPartOfALargeAnnouncement) {
  dds::RunAnnouncement a;
  a.process = "robot_2";
  a.files = {"team.yaml", "robot.yaml"};
  a.entries["graph"] = std::string(3 * dds::kAnnouncementPartBytes + 17, 'x');  // four parts
  a.entries["seed"] = "7";
  dds::DdsParticipant p(test_options());
  dds::RunAnnouncer announcer(p, a);
  std::this_thread::sleep_for(200ms);
  dds::DdsParticipant q(test_options());
  dds::RunListener listener(q);
  std::vector<dds::RunAnnouncement> got;
  for (int i = 0; i < 100 && got.empty(); ++i) {
    std::this_thread::sleep_for(50ms);
    got = listener.take();
  }
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0], a);
  EXPECT_EQ(listener.bad_parts(), 0u);
}

TEST(DdsAnnouncement, EncodingRoundTripsAndRefusesDamage) {
  dds::RunAnnouncement a;
  a.process = "plant";
  a.files = {"a.yaml"};
  a.entries = {{"graph", "components: []\n"}, {"override.x.k", "2"}};
  const std::vector<std::uint8_t> bytes = dds::encode_announcement(a);
  EXPECT_EQ(dds::decode_announcement(bytes), a);
  for (std::size_t cut = 0; cut < bytes.size(); ++cut)
    EXPECT_FALSE(dds::decode_announcement(std::vector<std::uint8_t>(bytes.begin(), bytes.begin() + cut)))
        << cut;
  std::vector<std::uint8_t> longer = bytes;
  longer.push_back(0);
  EXPECT_FALSE(dds::decode_announcement(longer));
}

}  // namespace
}  // namespace cohort::testing
