// Damaged files: bad chunk CRCs are reported and skipped, broken summaries fall back to a scan,
// files that are not MCAP get a clear error, and nothing crashes on random damage.
#include <gtest/gtest.h>

#include <random>

#include "tests/record/record_fixture.h"

using namespace cohort;
using namespace cohort::record;
using namespace cohort::record::testing;

namespace {

// Offset of the first byte of a chunk's records (after its fixed fields and compression name).
std::uint64_t records_start(const ChunkIndex& ci) {
  return ci.chunk_start_offset + kRecordPrefix + 8 + 8 + 8 + 4 + 4 + ci.compression.size() + 8;
}

// The messages of `sent` outside the half-open message range [from, to).
std::vector<Sent> without(const std::vector<Sent>& sent, std::size_t from, std::size_t to) {
  std::vector<Sent> out;
  for (std::size_t i = 0; i < sent.size(); ++i)
    if (i < from || i >= to) out.push_back(sent[i]);
  return out;
}

struct Damaged {
  Recording rec;
  std::vector<std::uint8_t> bytes;
  std::vector<ChunkIndex> chunks;
};

Damaged flip_in_chunk(const ScratchDir& dir, Compression c, std::size_t chunk, std::uint64_t into) {
  Damaged d;
  const std::string path = dir.file("ok.mcap");
  d.rec = write_recording(path, c, 300, 1024);
  McapReader r;
  EXPECT_TRUE(r.open(path)) << r.error();
  d.chunks = r.chunk_indexes();
  d.bytes = read_bytes(path);
  d.bytes[records_start(d.chunks[chunk]) + into] ^= 0x5A;
  return d;
}

}  // namespace

TEST(Damage, ABadChunkCrcIsReportedWithItsOffsetAndSkipped) {
  ScratchDir dir;
  // Uncompressed, so the flipped byte reaches the CRC check unchanged.
  Damaged d = flip_in_chunk(dir, Compression::None, 3, 40);
  const std::size_t from = d.rec.chunk_ends[2].second, to = d.rec.chunk_ends[3].second;
  const auto expected = without(d.rec.sent, from, to);

  McapReader r;
  ASSERT_TRUE(r.open_memory(d.bytes, "flipped.mcap"));
  EXPECT_TRUE(r.indexed()) << "the summary is intact";
  const auto got = read_all(r);
  expect_prefix(got, expected, expected.size(), "indexed");
  ASSERT_EQ(r.issues().size(), 1u) << r.issues_text();
  const Issue& i = r.issues()[0];
  EXPECT_EQ(i.kind, IssueKind::BadChunk);
  EXPECT_EQ(i.offset, d.chunks[3].chunk_start_offset);
  EXPECT_NE(i.text.find("chunk 4 at offset " + std::to_string(d.chunks[3].chunk_start_offset)),
            std::string::npos)
      << i.text;
  EXPECT_NE(i.text.find("CRC mismatch"), std::string::npos) << i.text;
  // Reading again reports nothing new.
  read_all(r);
  EXPECT_EQ(r.issues().size(), 1u);
  // verify() also finds that the data section no longer matches its CRC.
  const auto v = r.verify();
  bool data_crc = false, chunk = false;
  for (const auto& x : v) data_crc |= x.kind == IssueKind::BadDataCrc, chunk |= x.kind == IssueKind::BadChunk;
  EXPECT_TRUE(data_crc && chunk) << r.issues_text();

  // Without the summary the scan skips the same chunk.
  d.bytes.resize(d.bytes.size() - 10);
  McapReader s;
  ASSERT_TRUE(s.open_memory(d.bytes, "flipped-and-cut.mcap"));
  EXPECT_FALSE(s.indexed());
  expect_prefix(read_all(s), expected, expected.size(), "scanned");
  EXPECT_TRUE(has_issue(s, IssueKind::BadChunk)) << s.issues_text();
  EXPECT_EQ(s.statistics().message_count, expected.size());
}

TEST(Damage, ACorruptCompressedChunkIsReportedAndSkipped) {
  for (Compression c : {Compression::Lz4, Compression::Zstd}) {
    ScratchDir dir;
    Damaged d = flip_in_chunk(dir, c, 1, 30);
    const auto expected = without(d.rec.sent, d.rec.chunk_ends[0].second, d.rec.chunk_ends[1].second);
    McapReader r;
    ASSERT_TRUE(r.open_memory(d.bytes, "flipped.mcap"));
    expect_prefix(read_all(r), expected, expected.size(), mcap_name(c));
    ASSERT_TRUE(has_issue(r, IssueKind::BadChunk)) << r.issues_text();
    EXPECT_NE(r.issues_text().find("chunk 2 at offset"), std::string::npos) << r.issues_text();
  }
}

TEST(Damage, ABrokenSummaryFallsBackToScanning) {
  ScratchDir dir;
  const std::string path = dir.file("ok.mcap");
  const Recording rec = write_recording(path, Compression::Lz4, 200, 1024);
  auto bytes = read_bytes(path);
  bytes[rec.data_end + 13 + 20] ^= 0x01;  // inside the summary, after the Data End record
  McapReader r;
  ASSERT_TRUE(r.open_memory(bytes, "summary.mcap"));
  EXPECT_FALSE(r.indexed());
  EXPECT_TRUE(has_issue(r, IssueKind::SummaryUnusable)) << r.issues_text();
  EXPECT_NE(r.issues_text().find("summary CRC mismatch"), std::string::npos) << r.issues_text();
  expect_prefix(read_all(r), rec.sent, rec.sent.size(), "scanned");
  EXPECT_EQ(r.statistics().message_count, 200u);
}

TEST(Damage, AnImpossibleRecordLengthStopsTheScanWithoutAllocatingIt) {
  ScratchDir dir;
  const std::string path = dir.file("ok.mcap");
  const Recording rec = write_recording(path, Compression::Lz4, 200, 1024);
  auto bytes = read_bytes(path);
  // The length field of the record after chunk 2 now claims ~2^62 bytes.
  const std::uint64_t at = rec.chunk_ends[1].first;
  bytes[at + 8] = 0x40;
  bytes.resize(bytes.size() - 1);  // and the summary is gone
  McapReader r;
  ASSERT_TRUE(r.open_memory(bytes, "length.mcap"));
  EXPECT_TRUE(has_issue(r, IssueKind::Truncated)) << r.issues_text();
  expect_prefix(read_all(r), rec.sent, rec.chunk_ends[1].second, "before the bad length");
}

TEST(Damage, ADeclaredUncompressedSizeAboveTheLimitIsRefused) {
  ScratchDir dir;
  const std::string path = dir.file("ok.mcap");
  write_recording(path, Compression::Zstd, 100, 1024);
  McapReader r;
  ReaderOptions o;
  o.max_chunk_bytes = 256;  // every chunk is bigger than this
  ASSERT_TRUE(r.open(path, o)) << r.error();
  EXPECT_TRUE(read_all(r).empty());
  EXPECT_NE(r.issues_text().find("limit"), std::string::npos) << r.issues_text();
}

TEST(NotMcap, FilesThatAreNotMcapGetAClearError) {
  ScratchDir dir;
  McapReader r;
  const std::string text = dir.file("notes.txt");
  write_bytes(text, {'h', 'e', 'l', 'l', 'o', ' ', 'w', 'o', 'r', 'l', 'd', '\n'});
  EXPECT_FALSE(r.open(text));
  EXPECT_NE(r.error().find("notes.txt: not an MCAP file"), std::string::npos) << r.error();
  EXPECT_NE(r.error().find("68 65 6C 6C 6F"), std::string::npos) << r.error();

  const std::string empty = dir.file("empty.mcap");
  write_bytes(empty, {});
  EXPECT_FALSE(r.open(empty));
  EXPECT_NE(r.error().find("empty file (0 bytes)"), std::string::npos) << r.error();

  EXPECT_FALSE(r.open_memory({0x89, 'M', 'C', 'A', 'P', '1', '\r', '\n', 0, 0}, "v1.mcap"));
  EXPECT_NE(r.error().find("major version '1'"), std::string::npos) << r.error();

  EXPECT_FALSE(r.open(dir.file("missing.mcap")));
  EXPECT_NE(r.error().find("cannot open"), std::string::npos) << r.error();
  EXPECT_NE(r.error().find("missing.mcap"), std::string::npos) << r.error();

  EXPECT_FALSE(r.open(dir.file("")));  // a directory
  EXPECT_NE(r.error().find("not a regular file"), std::string::npos) << r.error();
}

TEST(Damage, RandomDamageNeverCrashesAndNeverInventsMessages) {
  ScratchDir dir;
  const std::string path = dir.file("ok.mcap");
  const Recording rec = write_recording(path, Compression::Lz4, 150, 700);
  const auto whole = read_bytes(path);
  std::mt19937 rng(7);
  for (int trial = 0; trial < 400; ++trial) {
    auto bytes = whole;
    const int flips = 1 + static_cast<int>(rng() % 4);
    for (int f = 0; f < flips; ++f) bytes[8 + rng() % (bytes.size() - 8)] = static_cast<std::uint8_t>(rng());
    if (trial % 2) bytes.resize(8 + rng() % (bytes.size() - 8));
    McapReader r;
    if (!r.open_memory(bytes, "random.mcap")) continue;
    r.verify();
    // With CRCs on, whatever comes out is a message that was written.
    auto cur = r.messages();
    std::size_t n = 0;
    while (const Message* m = cur.next()) {
      ++n;
      bool known = false;
      for (const auto& s : rec.sent)
        if (s.log_time == m->log_time && s.bytes.size() == m->size &&
            std::equal(s.bytes.begin(), s.bytes.end(), m->data)) {
          known = true;
          break;
        }
      ASSERT_TRUE(known) << "trial " << trial << ": an invented message at t=" << m->log_time;
    }
    ASSERT_LE(n, rec.sent.size());
  }
}
