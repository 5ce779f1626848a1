// Writer and reader agree: every record the writer puts in comes back out, for every compression.
#include <gtest/gtest.h>

#include "framework/record/crc32.h"
#include "framework/record/run_metadata.h"
#include "tests/record/record_fixture.h"

using namespace cohort;
using namespace cohort::record;
using namespace cohort::record::testing;

TEST(Crc32, MatchesTheStandardCheckValue) {
  // The CRC-32 check value of "123456789" is 0xCBF43926 (zlib, PNG, MCAP all use this CRC).
  EXPECT_EQ(crc32("123456789", 9), 0xCBF43926u);
  EXPECT_EQ(crc32("", 0), 0u);
  // Fed in pieces (crossing the 8-byte stride) it gives the same value.
  const std::string text = "The quick brown fox jumps over the lazy dog";
  Crc32 c;
  c.update(text.data(), 5);
  c.update(text.data() + 5, 17);
  c.update(text.data() + 22, text.size() - 22);
  EXPECT_EQ(c.value(), 0x414FA339u);
  EXPECT_EQ(crc32(text.data(), text.size()), 0x414FA339u);
}

TEST(Crc32, TheFastPathAgreesWithTheBitwiseDefinitionAtEveryLengthAndAlignment) {
  // The definition: one bit at a time, reflected polynomial 0xEDB88320.
  auto bitwise = [](const std::uint8_t* p, std::size_t n) {
    std::uint32_t c = 0xFFFFFFFFu;
    for (std::size_t i = 0; i < n; ++i) {
      c ^= p[i];
      for (int k = 0; k < 8; ++k) c = (c & 1u) ? (c >> 1) ^ 0xEDB88320u : c >> 1;
    }
    return c ^ 0xFFFFFFFFu;
  };
  std::vector<std::uint8_t> buf(5000);
  std::uint32_t x = 12345;
  for (auto& b : buf) b = static_cast<std::uint8_t>((x = x * 1664525u + 1013904223u) >> 24);
  for (std::size_t off = 0; off < 16; off += 5)
    for (std::size_t n = 0; n < 1200; n += (n < 300 ? 1 : 37)) {
      const std::uint32_t want = bitwise(buf.data() + off, n);
      ASSERT_EQ(crc32(buf.data() + off, n), want) << "offset " << off << " length " << n;
      ASSERT_EQ(crc32_tables(buf.data() + off, n), want) << "offset " << off << " length " << n;
    }
  // Running over pieces of every size gives the CRC of the whole.
  Crc32 c;
  for (std::size_t at = 0, step = 1; at < buf.size(); at += step, step = step * 3 % 701 + 1)
    c.update(buf.data() + at, std::min(step, buf.size() - at));
  EXPECT_EQ(c.value(), bitwise(buf.data(), buf.size()));
}

class RoundTrip : public ::testing::TestWithParam<Compression> {};

TEST_P(RoundTrip, EveryMessageSchemaChannelAndMetadataComesBack) {
  ScratchDir dir;
  const std::string path = dir.file("run.mcap");
  const Metadata run =
      run_metadata("graphs/demo.yaml", "clock: {mode: simulated}\n", 42, {{"plant.rate", "500"}});
  const Recording rec = write_recording(path, GetParam(), 600, 2048, {run});
  ASSERT_GT(rec.chunk_ends.size(), 5u) << "the test wants many chunks";

  McapReader r;
  ASSERT_TRUE(r.open(path)) << r.error();
  EXPECT_TRUE(r.indexed());
  EXPECT_TRUE(r.issues().empty()) << r.issues_text();
  EXPECT_EQ(r.header().library, std::string("cohort ") + cohort_version());

  // Schemas: one per message type, OMG IDL text from the type itself.
  ASSERT_EQ(r.schemas().size(), 2u);
  const Channel* robot1 = r.find_channel("/robot1/state");
  const Channel* team = r.find_channel("/team/states");
  ASSERT_NE(robot1, nullptr);
  ASSERT_NE(team, nullptr);
  EXPECT_EQ(robot1->message_encoding, "cdr");
  EXPECT_EQ(r.find_channel("/robot2/state")->schema_id, robot1->schema_id);
  const Schema& rs = r.schemas().at(robot1->schema_id);
  EXPECT_EQ(rs.name, "cohort::msgs::RobotState");
  EXPECT_EQ(rs.encoding, "omgidl");
  EXPECT_EQ(rs.data, idl_schema<msgs::RobotState>());
  EXPECT_EQ(r.schemas().at(team->schema_id).data, idl_schema<msgs::TeamStates>());

  // Statistics and chunk indexes.
  const Statistics& st = r.statistics();
  EXPECT_EQ(st.message_count, 600u);
  EXPECT_EQ(st.channel_count, 3u);
  EXPECT_EQ(st.schema_count, 2u);
  EXPECT_EQ(st.metadata_count, 1u);
  EXPECT_EQ(st.chunk_count, rec.chunk_ends.size());
  EXPECT_EQ(st.message_start_time, rec.sent.front().log_time);
  EXPECT_EQ(st.message_end_time, rec.sent.back().log_time);
  EXPECT_EQ(st.channel_message_counts.at(rec.robot1), 200u);
  EXPECT_EQ(st.channel_message_counts.at(rec.team), 200u);
  ASSERT_EQ(r.chunk_indexes().size(), rec.chunk_ends.size());
  for (std::size_t i = 0; i < rec.chunk_ends.size(); ++i) {
    const ChunkIndex& ci = r.chunk_indexes()[i];
    EXPECT_EQ(ci.chunk_start_offset + ci.chunk_length, rec.chunk_ends[i].first);
    EXPECT_EQ(ci.compression, mcap_name(GetParam()));
    EXPECT_FALSE(ci.message_index_offsets.empty());
  }

  // Metadata: the run description survives byte for byte.
  const Metadata* m = r.find_metadata(kRunMetadataName);
  ASSERT_NE(m, nullptr);
  EXPECT_EQ(m->entries.at("graph"), "clock: {mode: simulated}\n");
  EXPECT_EQ(m->entries.at("seed"), "42");
  EXPECT_EQ(m->entries.at("cohort_version"), cohort_version());
  EXPECT_EQ(run_overrides(*m), (std::map<std::string, std::string>{{"plant.rate", "500"}}));

  // Messages: all of them, in order, byte for byte; and they decode to what was encoded.
  const auto got = read_all(r);
  expect_prefix(got, rec.sent, rec.sent.size(), "indexed read");
  msgs::RobotState s;
  ASSERT_TRUE(decode_cdr(got[3].bytes.data(), got[3].bytes.size(), s));
  EXPECT_EQ(s, robot_state(3));
  msgs::TeamStates t;
  ASSERT_TRUE(decode_cdr(got[599].bytes.data(), got[599].bytes.size(), t));
  EXPECT_EQ(t.robots.size(), 599u % 5);

  EXPECT_TRUE(r.verify().empty()) << r.issues_text();
}

TEST_P(RoundTrip, TheSameFileReadByScanningGivesTheSameMessages) {
  ScratchDir dir;
  const std::string path = dir.file("run.mcap");
  const Recording rec = write_recording(path, GetParam(), 300);
  // Without the footer's magic the reader must scan; all chunks are complete.
  auto bytes = read_bytes(path);
  bytes.back() ^= 0xFF;
  McapReader r;
  ASSERT_TRUE(r.open_memory(bytes, "damaged-magic"));
  EXPECT_FALSE(r.indexed());
  expect_prefix(read_all(r), rec.sent, rec.sent.size(), "scanned read");
  EXPECT_EQ(r.statistics().message_count, 300u);
  EXPECT_EQ(r.channels().size(), 3u);
  EXPECT_EQ(r.schemas().size(), 2u);
  EXPECT_EQ(r.chunk_indexes().size(), rec.chunk_ends.size());
}

INSTANTIATE_TEST_SUITE_P(AllCompressions, RoundTrip,
                         ::testing::Values(Compression::None, Compression::Lz4, Compression::Zstd),
                         [](const auto& info) {
                           return std::string(info.param == Compression::None  ? "none"
                                              : info.param == Compression::Lz4 ? "lz4"
                                                                               : "zstd");
                         });

TEST(Writer, CompressionThreadsWriteTheSameBytes) {
  // The same messages with 0, 1 or 3 compression threads give identical files: threads change
  // when chunks are written, never what or in which order.
  ScratchDir dir;
  auto write = [&](const std::string& name, int threads) {
    WriterOptions o;
    o.compression = Compression::Lz4;
    o.chunk_size = 1500;
    o.compression_threads = threads;
    McapWriter w(dir.file(name), o);
    const auto a = w.add_channel("/robot1/state", msg_type<msgs::RobotState>());
    w.add_metadata(run_metadata("g.yaml", "x", 1));
    std::vector<std::uint8_t> bytes;
    for (int i = 0; i < 700; ++i) {
      if (i == 350) w.add_channel("/late", msg_type<msgs::TeamStates>());
      if (i == 400) w.add_metadata({"mid", {{"i", "400"}}});
      if (i == 500) w.flush();
      bytes.clear();
      encode_cdr(robot_state(i), bytes);
      w.write(i >= 350 && i % 2 ? 2 : a, 1000u * i, 1000u * i, bytes.data(), bytes.size());
    }
    w.finish();
    EXPECT_EQ(w.statistics().message_count, 700u);
    return read_bytes(dir.file(name));
  };
  const auto inline_bytes = write("inline.mcap", 0);
  EXPECT_TRUE(write("one.mcap", 1) == inline_bytes);
  EXPECT_TRUE(write("three.mcap", 3) == inline_bytes);
  McapReader r;
  ASSERT_TRUE(r.open(dir.file("three.mcap"))) << r.error();
  EXPECT_TRUE(r.issues().empty()) << r.issues_text();
  EXPECT_EQ(read_all(r).size(), 700u);
  ASSERT_NE(r.find_metadata("mid"), nullptr);
  EXPECT_TRUE(r.verify().empty()) << r.issues_text();
}

TEST(Writer, AChunkSpansAtMostChunkDurationOfLogTime) {
  ScratchDir dir;
  WriterOptions o;
  o.compression = Compression::None;
  o.chunk_size = 1u << 20;  // never reached here
  o.chunk_duration_ns = 1'000'000'000;
  McapWriter w(dir.file("slow.mcap"), o);
  const auto ch = w.add_channel("/robot1/state", msg_type<msgs::RobotState>());
  std::vector<std::uint8_t> bytes;
  encode_cdr(robot_state(1), bytes);
  for (int i = 0; i < 10; ++i) {  // one message every 0.4 s
    const std::uint64_t t = 400'000'000ull * i;
    w.write(ch, t, t, bytes.data(), bytes.size());
  }
  w.finish();
  // 0, 0.4, 0.8 | 1.2, 1.6, 2.0 | 2.4, 2.8, 3.2 | 3.6: a fourth message would stretch a chunk to 1.2 s.
  ASSERT_EQ(w.chunk_indexes().size(), 4u);
  for (const auto& ci : w.chunk_indexes())
    EXPECT_LE(ci.message_end_time - ci.message_start_time, 1'000'000'000u);
  EXPECT_EQ(w.chunk_indexes()[1].message_start_time, 1'200'000'000u);
}

TEST(Reader, SeeksByTimeAndFiltersByChannel) {
  ScratchDir dir;
  const std::string path = dir.file("run.mcap");
  const Recording rec = write_recording(path, Compression::Lz4, 900);
  McapReader r;
  ASSERT_TRUE(r.open(path)) << r.error();
  ReadOptions o;
  o.start = rec.sent[400].log_time;
  o.end = rec.sent[509].log_time;
  const auto got = read_all(r, o);
  ASSERT_EQ(got.size(), 110u);
  EXPECT_EQ(got.front().log_time, rec.sent[400].log_time);
  EXPECT_EQ(got.back().log_time, rec.sent[509].log_time);
  EXPECT_EQ(got.front().bytes, rec.sent[400].bytes);

  o.channels = {rec.team};
  const auto team = read_all(r, o);
  for (const auto& g : team) EXPECT_EQ(g.channel, rec.team);
  // Messages 400..509 with i % 3 == 2: 401, 404, ..., 509 -> 37 of them.
  EXPECT_EQ(team.size(), 37u);
  // A range between two messages holds none.
  ReadOptions gap;
  gap.start = rec.sent[10].log_time + 1;
  gap.end = rec.sent[11].log_time - 1;
  EXPECT_TRUE(read_all(r, gap).empty());
}

TEST(Reader, YieldsMessagesInLogTimeOrderEvenWhenWrittenOutOfOrder) {
  ScratchDir dir;
  const std::string path = dir.file("unordered.mcap");
  {
    WriterOptions o;
    o.compression = Compression::None;
    o.chunk_size = 200;  // several chunks whose time ranges overlap
    McapWriter w(path, o);
    const auto a = w.add_schema("raw", "", "");
    const auto c1 = w.add_channel(a, "/a", "x-raw");
    const auto c2 = w.add_channel(a, "/b", "x-raw");
    // times (ns): 50, 10, 30, 30, 20, 40, 10 with payloads naming their write index.
    const std::uint64_t times[] = {50, 10, 30, 30, 20, 40, 10};
    for (std::uint8_t i = 0; i < 7; ++i) {
      const std::vector<std::uint8_t> payload(40, i);
      w.write(i % 2 ? c2 : c1, times[i], times[i], payload.data(), payload.size());
    }
    w.finish();
  }
  McapReader r;
  ASSERT_TRUE(r.open(path)) << r.error();
  const auto got = read_all(r);
  ASSERT_EQ(got.size(), 7u);
  // Sorted by time; equal times keep write order (1 before 6, 2 before 3).
  const std::uint8_t order[] = {1, 6, 4, 2, 3, 5, 0};
  for (std::size_t k = 0; k < 7; ++k) EXPECT_EQ(got[k].bytes[0], order[k]) << "position " << k;
}

TEST(Reader, AFileWithZeroMessagesHasItsChannelsAndNoMessages) {
  ScratchDir dir;
  const std::string path = dir.file("empty.mcap");
  {
    McapWriter w(path);
    w.add_channel("/robot1/state", msg_type<msgs::RobotState>());
    w.finish();
  }
  McapReader r;
  ASSERT_TRUE(r.open(path)) << r.error();
  EXPECT_TRUE(r.indexed());
  EXPECT_TRUE(r.issues().empty()) << r.issues_text();
  EXPECT_EQ(r.statistics().message_count, 0u);
  EXPECT_EQ(r.statistics().chunk_count, 0u);
  EXPECT_EQ(r.channels().size(), 1u);
  EXPECT_TRUE(read_all(r).empty());
  EXPECT_TRUE(r.verify().empty()) << r.issues_text();
}

TEST(Reader, AWriterWithNothingAtAllMakesAValidFile) {
  ScratchDir dir;
  const std::string path = dir.file("nothing.mcap");
  { McapWriter w(path); }  // the destructor finishes the file
  McapReader r;
  ASSERT_TRUE(r.open(path)) << r.error();
  EXPECT_TRUE(r.issues().empty()) << r.issues_text();
  EXPECT_TRUE(r.channels().empty());
  EXPECT_TRUE(read_all(r).empty());
  EXPECT_TRUE(r.verify().empty());
}

TEST(Writer, RejectsUnknownChannelsAndUnwritablePaths) {
  ScratchDir dir;
  McapWriter w(dir.file("x.mcap"));
  const std::uint8_t b = 0;
  EXPECT_THROW(w.write(1, 0, 0, &b, 1), std::invalid_argument);
  EXPECT_THROW(w.add_channel(9, "/t", "cdr"), std::invalid_argument);
  try {
    McapWriter bad(dir.file("no/such/dir/x.mcap"));
    FAIL() << "expected RecordError";
  } catch (const RecordError& e) {
    EXPECT_NE(std::string(e.what()).find("no/such/dir/x.mcap"), std::string::npos) << e.what();
  }
}
