// Helpers for the recording tests: a scratch directory and a recording with known content.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "components/msgs/robot.h"
#include "framework/record/mcap_reader.h"
#include "framework/record/mcap_writer.h"

namespace cohort::record::testing {

/// A fresh directory under the system temp dir, removed at the end of the test.
class ScratchDir {
 public:
  ScratchDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    // The process id keeps concurrent runs (two build trees, ctest -j) out of each other's way.
    std::string name = std::string("cohort_record_") + std::to_string(::getpid()) + "_" +
                       info->test_suite_name() + "_" + info->name();
    for (char& c : name)
      if (c == '/') c = '_';
    path_ = std::filesystem::temp_directory_path() / name;
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

inline std::vector<std::uint8_t> read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<std::uint8_t>((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

inline void write_bytes(const std::string& path, const std::vector<std::uint8_t>& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

/// One message as the test wrote it.
struct Sent {
  std::uint16_t channel;
  std::uint32_t sequence;
  std::uint64_t log_time;
  std::vector<std::uint8_t> bytes;
};

/// A message as a reader returned it (copied out of the cursor).
struct Got {
  std::uint16_t channel;
  std::uint32_t sequence;
  std::uint64_t log_time;
  std::uint64_t publish_time;
  std::vector<std::uint8_t> bytes;
};

inline std::vector<Got> read_all(McapReader& r, const ReadOptions& o = {}) {
  std::vector<Got> out;
  auto cur = r.messages(o);
  while (const Message* m = cur.next())
    out.push_back({m->channel_id, m->sequence, m->log_time, m->publish_time,
                   std::vector<std::uint8_t>(m->data, m->data + m->size)});
  return out;
}

/// The robot state message number i carries: every field depends on i, so a message read back
/// at the wrong place or with a wrong byte does not compare equal.
inline msgs::RobotState robot_state(int i) {
  msgs::RobotState s;
  s.id = 1 + i % 3;
  s.pose = {0.5 * i, -0.25 * i, 0.001 * i};
  s.velocity = {1.0 + i, 2.0 - i, 3.0 * i};
  s.stamp = 1e-3 * i;
  return s;
}

/// A team message with i % 5 robots, so message sizes vary.
inline msgs::TeamStates team_states(int i) {
  msgs::TeamStates t;
  for (int k = 0; k < i % 5; ++k) t.robots.push_back(robot_state(i * 7 + k));
  return t;
}

/// A written recording and what went into it.
struct Recording {
  std::vector<Sent> sent;  ///< in write order
  /// For each chunk in file order: the file offset where it ends, and how many messages (from
  /// the start of `sent`) the chunks up to and including it hold.
  std::vector<std::pair<std::uint64_t, std::size_t>> chunk_ends;
  std::uint64_t data_end = 0;  ///< offset of the Data End record
  std::uint64_t file_size = 0;
  std::uint16_t robot1 = 0, robot2 = 0, team = 0;
};

/// Writes `count` messages round-robin on two RobotState channels and one TeamStates channel,
/// log time 1 ms apart, with small chunks so the file has many.
inline Recording write_recording(const std::string& path, Compression c, int count,
                                 std::size_t chunk_size = 2048, const std::vector<Metadata>& metadata = {}) {
  Recording rec;
  WriterOptions o;
  o.compression = c;
  o.chunk_size = chunk_size;
  McapWriter w(path, o);
  for (const auto& m : metadata) w.add_metadata(m);
  rec.robot1 = w.add_channel("/robot1/state", msg_type<msgs::RobotState>());
  rec.robot2 = w.add_channel("/robot2/state", msg_type<msgs::RobotState>());
  rec.team = w.add_channel("/team/states", msg_type<msgs::TeamStates>());
  std::uint32_t seq[4] = {0, 0, 0, 0};
  for (int i = 0; i < count; ++i) {
    std::vector<std::uint8_t> bytes;
    std::uint16_t ch;
    if (i % 3 == 2) {
      ch = rec.team;
      encode_cdr(team_states(i), bytes);
    } else {
      ch = i % 3 == 0 ? rec.robot1 : rec.robot2;
      encode_cdr(robot_state(i), bytes);
    }
    const std::uint64_t t = 1'000'000ull * static_cast<std::uint64_t>(i) + 5;
    const std::size_t chunks_before = w.chunk_indexes().size();
    w.write(ch, t, t, bytes.data(), bytes.size());
    rec.sent.push_back({ch, seq[ch]++, t, std::move(bytes)});
    if (w.chunk_indexes().size() != chunks_before) {
      const auto& ci = w.chunk_indexes().back();
      rec.chunk_ends.emplace_back(ci.chunk_start_offset + ci.chunk_length, rec.sent.size());
    }
  }
  w.flush();
  if (w.chunk_indexes().size() != rec.chunk_ends.size()) {
    const auto& ci = w.chunk_indexes().back();
    rec.chunk_ends.emplace_back(ci.chunk_start_offset + ci.chunk_length, rec.sent.size());
  }
  rec.data_end = w.position();
  w.finish();
  rec.file_size = std::filesystem::file_size(path);
  return rec;
}

/// Expects `got` to be exactly the first n messages of `sent`, field by field.
inline void expect_prefix(const std::vector<Got>& got, const std::vector<Sent>& sent, std::size_t n,
                          const std::string& where) {
  ASSERT_EQ(got.size(), n) << where;
  for (std::size_t i = 0; i < n; ++i) {
    ASSERT_EQ(got[i].channel, sent[i].channel) << where << " message " << i;
    ASSERT_EQ(got[i].sequence, sent[i].sequence) << where << " message " << i;
    ASSERT_EQ(got[i].log_time, sent[i].log_time) << where << " message " << i;
    ASSERT_EQ(got[i].publish_time, sent[i].log_time) << where << " message " << i;
    ASSERT_EQ(got[i].bytes, sent[i].bytes) << where << " message " << i;
  }
}

inline bool has_issue(const McapReader& r, IssueKind k) {
  for (const auto& i : r.issues())
    if (i.kind == k) return true;
  return false;
}

}  // namespace cohort::record::testing
