// A file cut at any byte yields exactly the messages of its complete chunks, with a warning.
#include <gtest/gtest.h>

#include <set>

#include "tests/record/record_fixture.h"

using namespace cohort;
using namespace cohort::record;
using namespace cohort::record::testing;

namespace {

// Messages the chunks wholly inside the first `size` bytes hold.
std::size_t complete_messages(const Recording& rec, std::uint64_t size) {
  std::size_t n = 0;
  for (const auto& [end, count] : rec.chunk_ends)
    if (end <= size) n = count;
  return n;
}

void check_cut(const Recording& rec, const std::vector<std::uint8_t>& whole, std::uint64_t cut) {
  const std::string where = "cut at byte " + std::to_string(cut) + " of " + std::to_string(whole.size());
  McapReader r;
  ASSERT_TRUE(r.open_memory(std::vector<std::uint8_t>(whole.begin(), whole.begin() + static_cast<long>(cut)),
                            "cut.mcap"))
      << where << ": " << r.error();
  EXPECT_FALSE(r.indexed()) << where;
  EXPECT_TRUE(has_issue(r, IssueKind::Truncated)) << where << "\n" << r.issues_text();
  EXPECT_FALSE(has_issue(r, IssueKind::BadChunk)) << where << "\n" << r.issues_text();
  const std::size_t expect = complete_messages(rec, cut);
  expect_prefix(read_all(r), rec.sent, expect, where);
  EXPECT_EQ(r.statistics().message_count, expect) << where;
}

class Truncation : public ::testing::TestWithParam<Compression> {};

}  // namespace

TEST_P(Truncation, EveryCutKeepsExactlyTheCompleteChunks) {
  ScratchDir dir;
  const std::string path = dir.file("whole.mcap");
  const Recording rec = write_recording(path, GetParam(), 240, 1024);
  const auto whole = read_bytes(path);
  ASSERT_EQ(whole.size(), rec.file_size);
  ASSERT_GT(rec.chunk_ends.size(), 8u);

  // The places that matter: around every chunk end (inside the chunk, exactly at its end,
  // inside its message indexes, inside the next chunk's header), around the data end, inside
  // the summary, the footer and the trailing magic.
  std::set<std::uint64_t> cuts = {1,
                                  4,
                                  7,
                                  8,
                                  9,
                                  12,
                                  rec.data_end,
                                  rec.data_end + 5,
                                  rec.data_end + 13,
                                  rec.data_end + 40,
                                  whole.size() - 37,
                                  whole.size() - 20,
                                  whole.size() - 8,
                                  whole.size() - 1};
  for (const auto& [end, n] : rec.chunk_ends)
    for (std::int64_t d : {-200, -30, -1, 0, 1, 9, 20, 60})
      if (static_cast<std::int64_t>(end) + d > 0 && end + d < whole.size()) cuts.insert(end + d);
  // And a sweep across the whole file.
  for (std::uint64_t c = 1; c < whole.size(); c += 97) cuts.insert(c);
  for (std::uint64_t cut : cuts) check_cut(rec, whole, cut);
}

INSTANTIATE_TEST_SUITE_P(AllCompressions, Truncation,
                         ::testing::Values(Compression::None, Compression::Lz4, Compression::Zstd),
                         [](const auto& info) {
                           return std::string(info.param == Compression::None  ? "none"
                                              : info.param == Compression::Lz4 ? "lz4"
                                                                               : "zstd");
                         });

TEST(Truncation, EveryByteOfASmallFile) {
  ScratchDir dir;
  const std::string path = dir.file("small.mcap");
  const Recording rec = write_recording(path, Compression::Lz4, 30, 512);
  const auto whole = read_bytes(path);
  for (std::uint64_t cut = 1; cut < whole.size(); ++cut) check_cut(rec, whole, cut);
}

TEST(Truncation, TheWarningSaysWhereAndWhatWasKept) {
  ScratchDir dir;
  const std::string path = dir.file("whole.mcap");
  const Recording rec = write_recording(path, Compression::Zstd, 120, 1024);
  const auto& [end3, n3] = rec.chunk_ends[2];
  const std::uint64_t cut = end3 + 25;  // inside what follows the third chunk
  const auto whole = read_bytes(path);
  const std::string cut_path = dir.file("cut.mcap");
  write_bytes(cut_path, std::vector<std::uint8_t>(whole.begin(), whole.begin() + static_cast<long>(cut)));
  McapReader r;
  ASSERT_TRUE(r.open(cut_path)) << r.error();
  const std::string text = r.issues_text();
  EXPECT_NE(text.find("cut.mcap"), std::string::npos) << text;
  EXPECT_NE(text.find("truncated"), std::string::npos) << text;
  EXPECT_NE(text.find("ends at byte " + std::to_string(cut)), std::string::npos) << text;
  EXPECT_NE(text.find("kept 3 complete chunks and " + std::to_string(n3) + " messages"), std::string::npos)
      << text;
}

TEST(Truncation, AFileStillBeingWrittenReadsUpToItsLastFlush) {
  // What a killed recorder leaves: everything handed to the OS, no summary.
  ScratchDir dir;
  const std::string path = dir.file("live.mcap");
  WriterOptions o;
  o.compression = Compression::Lz4;
  McapWriter w(path, o);
  const auto ch = w.add_channel("/robot1/state", msg_type<msgs::RobotState>());
  std::vector<std::uint8_t> bytes;
  for (int i = 0; i < 50; ++i) {
    bytes.clear();
    encode_cdr(robot_state(i), bytes);
    w.write(ch, 1000u * i, 1000u * i, bytes.data(), bytes.size());
  }
  w.flush();
  bytes.clear();
  encode_cdr(robot_state(50), bytes);
  w.write(ch, 50000, 50000, bytes.data(), bytes.size());  // in the open chunk: not in the file yet

  McapReader r;
  ASSERT_TRUE(r.open(path)) << r.error();
  EXPECT_FALSE(r.indexed());
  EXPECT_TRUE(has_issue(r, IssueKind::Truncated));
  const auto got = read_all(r);
  ASSERT_EQ(got.size(), 50u);
  msgs::RobotState s;
  ASSERT_TRUE(decode_cdr(got[49].bytes.data(), got[49].bytes.size(), s));
  EXPECT_EQ(s, robot_state(49));
  w.finish();
}
