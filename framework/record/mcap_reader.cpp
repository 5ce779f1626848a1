#include "framework/record/mcap_reader.h"

#include <algorithm>
#include <cstdio>

#include "framework/record/crc32.h"

namespace cohort::record {
namespace {

std::string hex_bytes(const std::uint8_t* p, std::size_t n) {
  std::string s;
  char buf[4];
  for (std::size_t i = 0; i < n; ++i) {
    std::snprintf(buf, sizeof buf, i == 0 ? "%02X" : " %02X", p[i]);
    s += buf;
  }
  return s;
}

std::uint64_t read_u64(const std::uint8_t* p) {
  std::uint64_t v;
  std::memcpy(&v, p, 8);
  return v;
}

// Reads one whole record (prefix included) at offset into out, checking its length first.
bool read_record(Source& src, std::uint64_t offset, std::uint64_t max_bytes, ByteBuffer& out,
                 std::string& why) {
  std::uint8_t prefix[kRecordPrefix];
  if (!src.read(offset, kRecordPrefix, prefix)) {
    why = "no record at offset " + std::to_string(offset);
    return false;
  }
  const std::uint64_t len = read_u64(prefix + 1);
  if (len > max_bytes || len > src.size() - offset - kRecordPrefix) {
    why = "the record at offset " + std::to_string(offset) + " declares an impossible length of " +
          std::to_string(len) + " bytes";
    return false;
  }
  out.resize(kRecordPrefix + len);
  if (!src.read(offset, kRecordPrefix + len, out.data())) {
    why = "cannot read the record at offset " + std::to_string(offset);
    return false;
  }
  return true;
}

}  // namespace

McapReader::McapReader() = default;
McapReader::~McapReader() = default;

bool McapReader::open(const std::string& path, ReaderOptions options) {
  std::string err;
  auto src = open_file_source(path, err);
  if (!src) {
    reset();
    error_ = err;
    return false;
  }
  return start(std::move(src), path, options);
}

bool McapReader::open_memory(std::vector<std::uint8_t> bytes, const std::string& name,
                             ReaderOptions options) {
  return start(memory_source(std::move(bytes)), name, options);
}

void McapReader::reset() {
  name_.clear();
  src_.reset();
  size_ = 0;
  error_.clear();
  indexed_ = false;
  issues_.clear();
  reported_chunks_.clear();
  header_ = Header{};
  schemas_.clear();
  channels_.clear();
  stats_ = Statistics{};
  chunks_.clear();
  metadata_.clear();
  loose_.clear();
}

bool McapReader::start(std::unique_ptr<Source> src, const std::string& name, ReaderOptions options) {
  reset();
  name_ = name;
  options_ = options;
  src_ = std::move(src);
  size_ = src_->size();

  if (size_ == 0) {
    error_ = name + ": empty file (0 bytes), not an MCAP recording";
    return false;
  }
  std::uint8_t head[kMagicSize];
  const std::size_t n = static_cast<std::size_t>(std::min<std::uint64_t>(size_, kMagicSize));
  if (!src_->read(0, n, head)) {
    error_ = name + ": cannot read the first bytes";
    return false;
  }
  if (std::memcmp(head, kMagic, n) != 0) {
    if (n >= 6 && std::memcmp(head, kMagic, 5) == 0) {
      error_ = name + ": MCAP major version '" + std::string(1, static_cast<char>(head[5])) +
               "' is not supported (this reader reads version '0')";
    } else {
      error_ = name + ": not an MCAP file (it starts with " + hex_bytes(head, n) +
               "; MCAP files start with 89 4D 43 41 50 30 0D 0A)";
    }
    return false;
  }
  if (size_ < kMagicSize) {
    issues_.push_back({IssueKind::Truncated, size_,
                       "the file is cut short after " + std::to_string(size_) +
                           " bytes, inside the leading magic: it holds no records"});
    return true;
  }
  std::string why;
  if (read_summary(why)) {
    indexed_ = true;
    return true;
  }
  if (!why.empty())
    issues_.push_back({IssueKind::SummaryUnusable, size_,
                       "summary unusable (" + why + "); scanning the file from the start instead"});
  header_ = Header{};
  schemas_.clear();
  channels_.clear();
  stats_ = Statistics{};
  chunks_.clear();
  metadata_.clear();
  std::vector<Issue> found;
  recover(found);
  for (auto& i : found) issues_.push_back(std::move(i));
  return true;
}

bool McapReader::read_summary(std::string& why) {
  why.clear();
  Footer f;
  ByteBuffer buf;
  if (!read_footer(f, why) || !load_summary(f, buf, why)) return false;
  std::vector<MetadataIndex> meta_index;
  bool has_stats = false;
  if (!parse_summary(f, buf, meta_index, has_stats, why)) return false;
  if (!has_stats) return false;                                   // count messages by scanning
  if (chunks_.empty() && stats_.message_count > 0) return false;  // messages outside chunks: scan
  std::sort(chunks_.begin(), chunks_.end(), [](const ChunkIndex& a, const ChunkIndex& b) {
    return a.chunk_start_offset < b.chunk_start_offset;
  });
  read_header_record();
  read_indexed_metadata(meta_index);
  return true;
}

bool McapReader::read_footer(Footer& f, std::string& why) {
  if (size_ < kMagicSize + kFooterAndMagic) return false;  // the scan reports the truncation
  std::uint8_t tail[kFooterAndMagic];
  const std::uint64_t footer_at = size_ - kFooterAndMagic;
  if (!src_->read(footer_at, kFooterAndMagic, tail)) return false;
  if (std::memcmp(tail + kFooterAndMagic - kMagicSize, kMagic, kMagicSize) != 0) return false;
  if (tail[0] != static_cast<std::uint8_t>(Op::Footer) || read_u64(tail + 1) != 20) {
    why = "the record before the trailing magic is not a Footer";
    return false;
  }
  parse_footer(tail + kRecordPrefix, 20, f);
  if (f.summary_start == 0) return false;  // a file without summary is read by scanning
  if (f.summary_start < kMagicSize || f.summary_start > footer_at) {
    why = "the Footer's summary_start " + std::to_string(f.summary_start) + " is outside the file";
    return false;
  }
  if (f.summary_offset_start != 0 &&
      (f.summary_offset_start < f.summary_start || f.summary_offset_start > footer_at)) {
    why = "the Footer's summary_offset_start " + std::to_string(f.summary_offset_start) +
          " is outside the summary";
    return false;
  }
  return true;
}

bool McapReader::load_summary(const Footer& f, ByteBuffer& buf, std::string& why) {
  const std::uint64_t summary_len = size_ - kFooterAndMagic - f.summary_start;
  if (summary_len > options_.max_chunk_bytes) {
    why = "the summary is " + std::to_string(summary_len) + " bytes, above the reader's limit";
    return false;
  }
  // The summary CRC runs up to and including the footer's summary_offset_start field.
  buf.resize(summary_len + kRecordPrefix + 16);
  if (!src_->read(f.summary_start, buf.size(), buf.data())) {
    why = "cannot read the summary";
    return false;
  }
  if (options_.check_crcs && f.summary_crc != 0) {
    const std::uint32_t got = crc32(buf.data(), buf.size());
    if (got != f.summary_crc) {
      why = "summary CRC mismatch: the footer says " + crc_text(f.summary_crc) + ", the bytes give " +
            crc_text(got);
      return false;
    }
  }
  return true;
}

bool McapReader::parse_summary(const Footer& f, const ByteBuffer& buf, std::vector<MetadataIndex>& meta_index,
                               bool& has_stats, std::string& why) {
  const std::uint64_t summary_len = size_ - kFooterAndMagic - f.summary_start;
  std::string bad;
  const bool whole =
      for_each_record(buf.data(), static_cast<std::size_t>(summary_len),
                      [&](std::uint8_t op, const std::uint8_t* p, std::size_t n, std::size_t at) {
                        // Data-section records lie before the summary.
                        const bool ok = summary_record(op, p, n, f.summary_start, meta_index, has_stats);
                        if (!ok)
                          bad = "the " + op_name(op) + " record at offset " +
                                std::to_string(f.summary_start + at) + " is malformed";
                        return ok;
                      });
  if (!whole) why = bad.empty() ? "the summary does not split into whole records" : bad;
  return whole;
}

bool McapReader::summary_record(std::uint8_t op, const std::uint8_t* p, std::size_t n, std::uint64_t data_end,
                                std::vector<MetadataIndex>& meta_index, bool& has_stats) {
  switch (static_cast<Op>(op)) {
    case Op::Schema: {
      Schema s;
      if (!parse_schema(p, n, s)) return false;
      if (s.id != 0) schemas_[s.id] = std::move(s);
      return true;
    }
    case Op::Channel: {
      Channel c;
      if (!parse_channel(p, n, c)) return false;
      channels_[c.id] = std::move(c);
      return true;
    }
    case Op::ChunkIndex: {
      ChunkIndex c;
      if (!parse_chunk_index(p, n, c) || c.chunk_start_offset < kMagicSize ||
          c.chunk_length < kRecordPrefix || c.chunk_start_offset > data_end ||
          c.chunk_length > data_end - c.chunk_start_offset)
        return false;
      chunks_.push_back(std::move(c));
      return true;
    }
    case Op::Statistics: return has_stats = parse_statistics(p, n, stats_);
    case Op::MetadataIndex: {
      MetadataIndex m;
      if (!parse_metadata_index(p, n, m) || m.offset < kMagicSize || m.offset > data_end ||
          m.length > data_end - m.offset)
        return false;
      meta_index.push_back(std::move(m));
      return true;
    }
    default: return true;  // summary offsets, attachment indexes, records we do not use
  }
}

void McapReader::read_header_record() {
  ByteBuffer rec;
  std::string err;
  if (read_record(*src_, kMagicSize, options_.max_chunk_bytes, rec, err) &&
      rec.data()[0] == static_cast<std::uint8_t>(Op::Header)) {
    if (!parse_header(rec.data() + kRecordPrefix, rec.size() - kRecordPrefix, header_))
      issues_.push_back({IssueKind::BadRecord, kMagicSize, "the Header record is malformed"});
  } else {
    issues_.push_back({IssueKind::BadRecord, kMagicSize, "the file does not start with a Header record"});
  }
}

void McapReader::read_indexed_metadata(const std::vector<MetadataIndex>& meta_index) {
  ByteBuffer rec;
  std::string err;
  for (const auto& m : meta_index) {
    Metadata md;
    if (read_record(*src_, m.offset, options_.max_chunk_bytes, rec, err) && rec.size() == m.length &&
        rec.data()[0] == static_cast<std::uint8_t>(Op::Metadata) &&
        parse_metadata(rec.data() + kRecordPrefix, rec.size() - kRecordPrefix, md)) {
      metadata_.push_back(std::move(md));
    } else {
      issues_.push_back({IssueKind::BadRecord, m.offset,
                         "the Metadata record \"" + m.name + "\" the summary points to at offset " +
                             std::to_string(m.offset) + " is missing or malformed"});
    }
  }
}

bool McapReader::load_chunk(std::uint64_t offset, std::uint64_t length, ByteBuffer& out, ChunkHeader& header,
                            std::string& why) {
  ByteBuffer rec;
  if (!read_record(*src_, offset, options_.max_chunk_bytes, rec, why)) return false;
  if (rec.data()[0] != static_cast<std::uint8_t>(Op::Chunk)) {
    why = "there is a " + op_name(rec.data()[0]) + " record where the index says a Chunk is";
    return false;
  }
  if (length != 0 && rec.size() != length) {
    why = "the Chunk record is " + std::to_string(rec.size()) + " bytes, the index says " +
          std::to_string(length);
    return false;
  }
  return decode_chunk(rec.data() + kRecordPrefix, rec.size() - kRecordPrefix, out, header, why);
}

bool McapReader::decode_chunk(const std::uint8_t* content, std::size_t n, ByteBuffer& out,
                              ChunkHeader& header, std::string& why) {
  if (!parse_chunk(content, n, header)) {
    why = "the Chunk record's fields are malformed";
    return false;
  }
  if (header.compression.empty()) {
    if (header.uncompressed_size != header.records_size) {
      why = "uncompressed chunk declares " + std::to_string(header.uncompressed_size) + " bytes but holds " +
            std::to_string(header.records_size);
      return false;
    }
    out.clear();
    out.bytes(header.records, static_cast<std::size_t>(header.records_size));
  } else if (!decompressor_.decompress(header.compression, header.records,
                                       static_cast<std::size_t>(header.records_size),
                                       header.uncompressed_size, options_.max_chunk_bytes, out, why)) {
    return false;
  }
  if (options_.check_crcs && header.uncompressed_crc != 0) {
    const std::uint32_t got = crc32(out.data(), out.size());
    if (got != header.uncompressed_crc) {
      why = "CRC mismatch: the chunk says " + crc_text(header.uncompressed_crc) + ", its records give " +
            crc_text(got);
      return false;
    }
  }
  header.records = nullptr;  // pointed into the record, which the caller may free
  return true;
}

void McapReader::report_bad_chunk(std::uint64_t offset, std::uint32_t ordinal, const std::string& why) {
  if (!reported_chunks_.insert(offset).second) return;
  issues_.push_back({IssueKind::BadChunk, offset,
                     "chunk " + std::to_string(ordinal) + " at offset " + std::to_string(offset) + ": " +
                         why + "; its messages are skipped"});
}

std::vector<Issue> McapReader::verify() {
  std::vector<Issue> found;
  if (!src_) return found;
  // A reader that fell back to scanning has already recorded why; report it again here.
  for (const auto& i : issues_)
    if (i.kind == IssueKind::SummaryUnusable) found.push_back(i);
  if (size_ >= kMagicSize) check_records(found);
  for (const auto& f : found) {
    const bool known = std::any_of(issues_.begin(), issues_.end(),
                                   [&](const Issue& i) { return i.kind == f.kind && i.offset == f.offset; });
    if (!known) issues_.push_back(f);
  }
  return found;
}

std::string McapReader::issues_text(std::size_t from) const {
  std::string s;
  for (std::size_t k = from; k < issues_.size(); ++k)
    s += "warning: " + name_ + ": " + issues_[k].text + "\n";
  return s;
}

const Channel* McapReader::find_channel(const std::string& topic) const {
  for (const auto& [id, c] : channels_)
    if (c.topic == topic) return &c;
  return nullptr;
}

const Metadata* McapReader::find_metadata(const std::string& name) const {
  for (const auto& m : metadata_)
    if (m.name == name) return &m;
  return nullptr;
}

MessageCursor McapReader::messages(const ReadOptions& options) {
  std::vector<MessageCursor::Block> blocks;
  for (std::size_t i = 0; i < chunks_.size(); ++i) {
    const ChunkIndex& c = chunks_[i];
    blocks.push_back({true, c.chunk_start_offset, c.chunk_length, c.message_start_time, c.message_end_time,
                      static_cast<std::uint32_t>(i + 1)});
  }
  blocks.insert(blocks.end(), loose_.begin(), loose_.end());
  std::stable_sort(blocks.begin(), blocks.end(), [](const auto& a, const auto& b) {
    return a.start != b.start ? a.start < b.start : a.offset < b.offset;
  });
  return MessageCursor(this, options, std::move(blocks));
}

}  // namespace cohort::record
