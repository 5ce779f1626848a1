// McapReader: reads MCAP files, through the summary when it is intact, by scanning otherwise.
//
// open() first tries the footer and summary (checked against the summary CRC): schemas,
// channels, statistics, metadata and chunk indexes come from there, and messages are read by
// seeking to the chunks that overlap the requested time range. When the footer or summary is
// missing or broken (a recorder killed mid-run, a file cut short, a flipped bit) the reader
// scans the file from the start instead: every complete chunk with a good CRC and every complete
// record outside chunks is kept, and what was lost is reported in issues() with its offset.
// A chunk with a bad CRC is reported and skipped in either mode. Nothing read from the file is
// trusted as a size before it has been checked against what is there.
//
// A reader and its cursors are used by one thread at a time.
#pragma once

#include <cstdint>
#include <limits>
#include <map>
#include <memory>
#include <queue>
#include <set>
#include <string>
#include <vector>

#include "framework/record/byte_buffer.h"
#include "framework/record/compression.h"
#include "framework/record/file_source.h"
#include "framework/record/mcap_records.h"

namespace cohort::record {

struct ReaderOptions {
  std::uint64_t max_chunk_bytes = 1ull << 30;  ///< refuse records and chunks larger than this [bytes]
  bool check_crcs = true;                      ///< check chunk and summary CRCs
};

/// What a problem in a file is about.
enum class IssueKind {
  Truncated,        ///< the file ends inside a record (or without footer)
  BadChunk,         ///< a chunk failed its CRC, decompression or parsing, and was skipped
  BadRecord,        ///< a record outside chunks is malformed, or a length is impossible
  SummaryUnusable,  ///< footer or summary missing or broken: the file was scanned instead
  BadDataCrc,       ///< the data section does not match the Data End CRC
};

/// A problem found in a file, with the offset it is at; `text` is meant for people.
struct Issue {
  IssueKind kind;
  std::uint64_t offset = 0;  ///< file offset of the record concerned [bytes]
  std::string text;
};

/// Which messages MessageCursor yields.
struct ReadOptions {
  std::uint64_t start = 0;                                        ///< earliest log_time [ns]
  std::uint64_t end = std::numeric_limits<std::uint64_t>::max();  ///< latest log_time [ns], inclusive
  std::vector<std::uint16_t> channels;                            ///< empty: every channel
};

class McapReader;

/// Messages in log_time order (file order among equal times). Holds at most the chunks that
/// overlap in time in memory. The reader must outlive its cursors.
class MessageCursor {
 public:
  /// The next message, or nullptr when there are no more. The message and its data stay valid
  /// until the next call.
  const Message* next();

 private:
  friend class McapReader;
  struct Block {  // a chunk, or one message record outside chunks
    bool chunk = true;
    std::uint64_t offset = 0, length = 0;
    std::uint64_t start = 0, end = 0;  // log_time range [ns]
    std::uint32_t ordinal = 0;         // chunk number in the file, from 1
  };
  struct Pending {
    std::uint64_t log_time;
    std::uint64_t block_offset;  // with `index`, breaks ties between equal times by file order
    std::uint64_t index;         // position of the message in its block
    std::shared_ptr<const ByteBuffer> buffer;
    std::size_t at;  // offset of the Message record's content in buffer
    std::size_t len;
    bool operator>(const Pending& o) const {
      if (log_time != o.log_time) return log_time > o.log_time;
      if (block_offset != o.block_offset) return block_offset > o.block_offset;
      return index > o.index;
    }
  };
  MessageCursor(McapReader* reader, ReadOptions options, std::vector<Block> blocks);
  bool wanted(std::uint16_t channel, std::uint64_t t) const;
  void load(std::size_t b);

  McapReader* reader_;
  ReadOptions options_;
  std::vector<bool> channel_wanted_;  // by channel id; empty = all
  std::vector<Block> blocks_;         // sorted by start time
  std::size_t next_block_ = 0;
  std::priority_queue<Pending, std::vector<Pending>, std::greater<Pending>> pending_;
  std::shared_ptr<const ByteBuffer> current_buffer_;
  Message current_;
};

class McapReader {
 public:
  McapReader();
  ~McapReader();
  McapReader(const McapReader&) = delete;
  McapReader& operator=(const McapReader&) = delete;

  /// Opens a recording. False, with error() saying why, when the file cannot be read, is empty
  /// or is not MCAP. A damaged MCAP file opens: what was lost is listed in issues().
  bool open(const std::string& path, ReaderOptions options = {});
  /// The same over bytes in memory; `name` is used in messages.
  bool open_memory(std::vector<std::uint8_t> bytes, const std::string& name = "<memory>",
                   ReaderOptions options = {});
  const std::string& error() const { return error_; }

  /// True when the summary was used; false when the file was scanned.
  bool indexed() const { return indexed_; }
  /// Problems found so far (reading messages may add bad chunks).
  const std::vector<Issue>& issues() const { return issues_; }
  /// The issues from the `from`-th on as lines "warning: FILE: ..." for people.
  std::string issues_text(std::size_t from = 0) const;

  std::uint64_t file_size() const { return size_; }
  const Header& header() const { return header_; }
  const std::map<std::uint16_t, Schema>& schemas() const { return schemas_; }
  const std::map<std::uint16_t, Channel>& channels() const { return channels_; }
  /// The channel with this topic, or nullptr.
  const Channel* find_channel(const std::string& topic) const;
  /// From the summary, or counted while scanning (then only intact chunks count).
  const Statistics& statistics() const { return stats_; }
  /// The file's chunks; when scanned, only the intact ones.
  const std::vector<ChunkIndex>& chunk_indexes() const { return chunks_; }
  const std::vector<Metadata>& metadata() const { return metadata_; }
  /// The first Metadata record named `name`, or nullptr.
  const Metadata* find_metadata(const std::string& name) const;

  /// Messages of channels and times chosen by options.
  MessageCursor messages(const ReadOptions& options = {});

  /// Reads the whole file and checks everything: every chunk CRC, the data-section CRC, the
  /// summary. Returns the problems found (also added to issues()); empty means the file is sound.
  std::vector<Issue> verify();

 private:
  friend class MessageCursor;
  void reset();
  bool start(std::unique_ptr<Source> src, const std::string& name, ReaderOptions options);
  class ScanHandler;  // what a scan does with each kind of record (mcap_scan.cpp)
  class Recovery;     // the handler that keeps every intact record
  class Scan;         // the walk over the records from the leading magic

  // The summary: false, with `why` empty when there is none and set when it is unusable.
  bool read_summary(std::string& why);
  bool read_footer(Footer& f, std::string& why);
  bool load_summary(const Footer& f, ByteBuffer& buf, std::string& why);  // its bytes, CRC checked
  bool parse_summary(const Footer& f, const ByteBuffer& buf, std::vector<MetadataIndex>& meta_index,
                     bool& has_stats, std::string& why);
  // Keeps one summary record; false when it is malformed or points outside the data section.
  bool summary_record(std::uint8_t op, const std::uint8_t* p, std::size_t n, std::uint64_t data_end,
                      std::vector<MetadataIndex>& meta_index, bool& has_stats);
  void read_header_record();
  void read_indexed_metadata(const std::vector<MetadataIndex>& meta_index);
  // Scans the file from the start and keeps every intact record (no usable summary).
  void recover(std::vector<Issue>& found);
  // Scans the file from the start and checks every record, keeping nothing (verify()).
  void check_records(std::vector<Issue>& found);
  // Reads, decompresses and checks the chunk at offset; on success `out` holds its records.
  bool load_chunk(std::uint64_t offset, std::uint64_t length, ByteBuffer& out, ChunkHeader& header,
                  std::string& why);
  // The same for a Chunk record's content already in memory.
  bool decode_chunk(const std::uint8_t* content, std::size_t n, ByteBuffer& out, ChunkHeader& header,
                    std::string& why);
  void report_bad_chunk(std::uint64_t offset, std::uint32_t ordinal, const std::string& why);

  std::string name_;
  ReaderOptions options_;
  std::unique_ptr<Source> src_;
  std::uint64_t size_ = 0;
  std::string error_;
  bool indexed_ = false;
  std::vector<Issue> issues_;
  std::set<std::uint64_t> reported_chunks_;  // bad chunk offsets already in issues_

  Header header_;
  std::map<std::uint16_t, Schema> schemas_;
  std::map<std::uint16_t, Channel> channels_;
  Statistics stats_;
  std::vector<ChunkIndex> chunks_;
  std::vector<Metadata> metadata_;
  std::vector<MessageCursor::Block> loose_;  // message records outside chunks (scanned files)
  Decompressor decompressor_;
};

}  // namespace cohort::record
