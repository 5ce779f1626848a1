// Writes the recordings the conformance script reads with @mcap/core, and expected.json: what
// went into each (channels, schemas, metadata, every message's bytes), so the script can compare.
// Usage: record_conformance_writer OUT_DIR
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "components/msgs/robot.h"
#include "framework/record/mcap_writer.h"
#include "framework/record/recorder.h"
#include "framework/record/run_metadata.h"

using namespace cohort;
using namespace cohort::record;

namespace {

struct Written {
  std::uint16_t channel;
  std::uint32_t sequence;
  std::uint64_t time;
  std::vector<std::uint8_t> bytes;
};

struct ChannelInfo {
  std::uint16_t id;
  std::string topic;
  const MsgType* type;
};

struct FileExpectation {
  std::string file;
  std::string compression;
  std::vector<ChannelInfo> channels;
  std::vector<Metadata> metadata;
  std::vector<Written> messages;
};

msgs::RobotState robot_state(int i) {
  msgs::RobotState s;
  s.id = 1 + i % 3;
  s.pose = {0.5 * i, -0.25 * i, 0.001 * i};
  s.velocity = {1.0 + i, 2.0 - i, 3.0 * i};
  s.stamp = 1e-3 * i;
  return s;
}

msgs::TeamStates team_states(int i) {
  msgs::TeamStates t;
  for (int k = 0; k < i % 5; ++k) t.robots.push_back(robot_state(i * 7 + k));
  return t;
}

std::string json_str(std::string_view s) {
  std::string out;
  append_json_string(out, s);
  return out;
}

std::string hex(const std::vector<std::uint8_t>& b) {
  static const char* digits = "0123456789abcdef";
  std::string s;
  for (std::uint8_t v : b) s += digits[v >> 4], s += digits[v & 15];
  return s;
}

std::string to_json(const FileExpectation& f) {
  std::string j =
      "{\"file\":" + json_str(f.file) + ",\"compression\":" + json_str(f.compression) + ",\"channels\":[";
  for (std::size_t i = 0; i < f.channels.size(); ++i) {
    const auto& c = f.channels[i];
    j += std::string(i ? "," : "") + "{\"id\":" + std::to_string(c.id) + ",\"topic\":" + json_str(c.topic) +
         ",\"schema_name\":" + json_str(c.type->name) +
         ",\"schema_encoding\":\"omgidl\",\"schema_data\":" + json_str(c.type->idl()) +
         ",\"message_encoding\":\"cdr\"}";
  }
  j += "],\"metadata\":[";
  for (std::size_t i = 0; i < f.metadata.size(); ++i) {
    j += std::string(i ? "," : "") + "{\"name\":" + json_str(f.metadata[i].name) + ",\"entries\":{";
    bool first = true;
    for (const auto& [k, v] : f.metadata[i].entries) {
      j += std::string(first ? "" : ",") + json_str(k) + ":" + json_str(v);
      first = false;
    }
    j += "}}";
  }
  j += "],\"messages\":[";
  for (std::size_t i = 0; i < f.messages.size(); ++i) {
    const auto& m = f.messages[i];
    j += std::string(i ? "," : "") + "{\"channel\":" + std::to_string(m.channel) +
         ",\"sequence\":" + std::to_string(m.sequence) + ",\"log_time\":\"" + std::to_string(m.time) +
         "\",\"data\":\"" + hex(m.bytes) + "\"}";
  }
  return j + "]}";
}

// A file written with McapWriter directly: three channels, varying sizes, two metadata records.
FileExpectation write_with_writer(const std::string& dir, const std::string& name, Compression c, int count) {
  FileExpectation f;
  f.file = name;
  f.compression = mcap_name(c);
  WriterOptions o;
  o.compression = c;
  o.chunk_size = 8192;
  McapWriter w(dir + "/" + name, o);
  f.metadata.push_back(run_metadata("graphs/demo.yaml", "clock: {mode: simulated, step: 0.001}\n", 7,
                                    {{"plant.rate", "500"}}));
  f.metadata.push_back({"notes", {{"purpose", "conformance"}, {"unicode", "\xc3\xa9t\xc3\xa9"}}});
  for (const auto& m : f.metadata) w.add_metadata(m);
  const MsgType* rs = msg_type<msgs::RobotState>();
  const MsgType* ts = msg_type<msgs::TeamStates>();
  f.channels.push_back({w.add_channel("/robot1/state", rs), "/robot1/state", rs});
  f.channels.push_back({w.add_channel("/robot2/state", rs), "/robot2/state", rs});
  f.channels.push_back({w.add_channel("/team/states", ts), "/team/states", ts});
  std::uint32_t seq[4] = {};
  for (int i = 0; i < count; ++i) {
    Written m;
    m.channel = f.channels[i % 3].id;
    if (i % 3 == 2)
      encode_cdr(team_states(i), m.bytes);
    else
      encode_cdr(robot_state(i), m.bytes);
    m.time = 1'700'000'000'000'000'000ull + 1'000'000ull * i;  // wall-clock-like, above 2^53 ns
    m.sequence = seq[m.channel]++;
    w.write(m.channel, m.time, m.time, m.bytes.data(), m.bytes.size());
    f.messages.push_back(std::move(m));
  }
  w.finish();
  return f;
}

// A file written through the background Recorder.
FileExpectation write_with_recorder(const std::string& dir, const std::string& name, int count) {
  FileExpectation f;
  f.file = name;
  f.compression = "lz4";
  RecorderOptions o;
  o.writer.chunk_size = 4096;
  o.metadata.push_back(run_metadata("graphs/demo.yaml", "components: []\n", 3));
  f.metadata = o.metadata;
  Recorder rec(dir + "/" + name, o);
  const MsgType* rs = msg_type<msgs::RobotState>();
  f.channels.push_back({rec.add_channel("/robot1/state", rs), "/robot1/state", rs});
  std::uint32_t seq = 0;
  for (int i = 0; i < count; ++i) {
    const msgs::RobotState s = robot_state(i);
    Written m{f.channels[0].id, seq++, 1000ull * i, {}};
    encode_cdr(s, m.bytes);
    if (!rec.push(m.channel, static_cast<std::int64_t>(m.time), &s)) {
      std::fprintf(stderr, "recorder dropped a message\n");
      std::exit(1);
    }
    f.messages.push_back(std::move(m));
  }
  const RecordSummary sum = rec.finish();
  if (!sum.ok() || sum.written != static_cast<std::uint64_t>(count)) {
    std::fprintf(stderr, "recorder failed: %s\n", sum.error.c_str());
    std::exit(1);
  }
  return f;
}

// Channels but no messages.
FileExpectation write_empty(const std::string& dir, const std::string& name) {
  FileExpectation f;
  f.file = name;
  f.compression = "zstd";
  McapWriter w(dir + "/" + name);
  const MsgType* rs = msg_type<msgs::RobotState>();
  f.channels.push_back({w.add_channel("/robot1/state", rs), "/robot1/state", rs});
  w.finish();
  return f;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUT_DIR\n", argv[0]);
    return 2;
  }
  const std::string dir = argv[1];
  std::filesystem::create_directories(dir);
  std::vector<FileExpectation> files;
  files.push_back(write_with_writer(dir, "none.mcap", Compression::None, 400));
  files.push_back(write_with_writer(dir, "lz4.mcap", Compression::Lz4, 400));
  files.push_back(write_with_writer(dir, "zstd.mcap", Compression::Zstd, 400));
  files.push_back(write_with_recorder(dir, "recorder.mcap", 1000));
  files.push_back(write_empty(dir, "empty.mcap"));
  std::ofstream out(dir + "/expected.json");
  out << "[\n";
  for (std::size_t i = 0; i < files.size(); ++i) out << (i ? ",\n" : "") << to_json(files[i]);
  out << "\n]\n";
  return out.good() ? 0 : 1;
}
