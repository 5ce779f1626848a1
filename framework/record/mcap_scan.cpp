// The scan of a file from its leading magic, record by record: how open() reads a file whose
// summary is missing or broken (Recovery keeps every intact record) and how verify() checks a
// whole file (the plain ScanHandler keeps nothing). Scan frames the records and checks what
// every scan checks: lengths against the file, the data-section CRC, Data End, the Footer and the
// chunks' CRCs; the handler has one method per record kind for the rest.
#include <algorithm>
#include <cstring>

#include "framework/record/crc32.h"
#include "framework/record/mcap_reader.h"

namespace cohort::record {

/// What a scan does with the records it finds; each returns false when its record is malformed.
/// This base keeps nothing and checks nothing more than Scan does: verify()'s scan.
class McapReader::ScanHandler {
 public:
  virtual ~ScanHandler() = default;
  virtual bool header(const std::uint8_t*, std::size_t) { return true; }
  virtual bool schema(const std::uint8_t*, std::size_t) { return true; }
  virtual bool channel(const std::uint8_t*, std::size_t) { return true; }
  /// A Message record outside chunks, at `offset` and `length` bytes long with its prefix.
  virtual bool message(std::uint64_t /*offset*/, std::uint64_t /*length*/, const std::uint8_t*, std::size_t) {
    return true;
  }
  virtual bool metadata(const std::uint8_t*, std::size_t) { return true; }
  virtual void attachment() {}
  /// A chunk that decompressed and matched its CRC, `records` its content; false, with `why`,
  /// when they do not parse.
  virtual bool chunk(std::uint64_t /*offset*/, std::uint64_t /*length*/, const ChunkHeader&,
                     const ByteBuffer& /*records*/, std::string& /*why*/) {
    return true;
  }
  /// The chunk at `offset` was bad; Scan reports it.
  virtual void bad_chunk(std::uint64_t /*offset*/) {}
  /// What was kept, for the truncation report ("; kept 3 complete chunks and 40 messages").
  virtual std::string kept() const { return {}; }
};

/// Keeps every intact record in the reader, and counts the statistics a summary would have held.
class McapReader::Recovery final : public McapReader::ScanHandler {
 public:
  explicit Recovery(McapReader& r) : r_(r) {}

  bool header(const std::uint8_t* p, std::size_t n) override { return parse_header(p, n, r_.header_); }
  bool schema(const std::uint8_t* p, std::size_t n) override {
    Schema s;
    if (!parse_schema(p, n, s)) return false;
    if (s.id != 0) r_.schemas_.emplace(s.id, std::move(s));
    return true;
  }
  bool channel(const std::uint8_t* p, std::size_t n) override {
    Channel c;
    if (!parse_channel(p, n, c)) return false;
    r_.channels_.emplace(c.id, std::move(c));
    return true;
  }
  bool message(std::uint64_t offset, std::uint64_t length, const std::uint8_t* p, std::size_t n) override {
    Message m;
    if (!parse_message(p, n, m)) return false;
    r_.loose_.push_back({false, offset, length, m.log_time, m.log_time, 0});
    count(m.channel_id, m.log_time);
    ++kept_messages_;
    return true;
  }
  bool metadata(const std::uint8_t* p, std::size_t n) override {
    Metadata m;
    if (!parse_metadata(p, n, m)) return false;
    r_.metadata_.push_back(std::move(m));
    ++st_.metadata_count;
    return true;
  }
  void attachment() override { ++st_.attachment_count; }
  bool chunk(std::uint64_t offset, std::uint64_t length, const ChunkHeader& h, const ByteBuffer& records,
             std::string& why) override;
  void bad_chunk(std::uint64_t offset) override { r_.reported_chunks_.insert(offset); }  // cursors skip it
  std::string kept() const override {
    return "; kept " + std::to_string(good_chunks_) + " complete chunk" + (good_chunks_ == 1 ? "" : "s") +
           " and " + std::to_string(kept_messages_) + " message" + (kept_messages_ == 1 ? "" : "s");
  }
  /// Stores the statistics in the reader; call once the scan is over.
  void finish() {
    st_.schema_count = static_cast<std::uint16_t>(r_.schemas_.size());
    st_.channel_count = static_cast<std::uint32_t>(r_.channels_.size());
    st_.chunk_count = static_cast<std::uint32_t>(r_.chunks_.size());
    r_.stats_ = std::move(st_);
  }

 private:
  using Stamps = std::vector<std::pair<std::uint16_t, std::uint64_t>>;  // channel, log_time
  void count(std::uint16_t channel, std::uint64_t t) {
    if (st_.message_count == 0 || t < st_.message_start_time) st_.message_start_time = t;
    if (st_.message_count == 0 || t > st_.message_end_time) st_.message_end_time = t;
    ++st_.message_count;
    ++st_.channel_message_counts[channel];
  }
  void index(std::uint64_t offset, std::uint64_t length, const ChunkHeader& h, const Stamps& msgs);

  McapReader& r_;
  Statistics st_;
  std::uint32_t good_chunks_ = 0;
  std::uint64_t kept_messages_ = 0;
};

bool McapReader::Recovery::chunk(std::uint64_t offset, std::uint64_t length, const ChunkHeader& h,
                                 const ByteBuffer& records, std::string& why) {
  Stamps msgs;
  std::vector<Schema> schemas;
  std::vector<Channel> channels;
  const bool ok = for_each_record(records.data(), records.size(),
                                  [&](std::uint8_t op, const std::uint8_t* p, std::size_t n, std::size_t) {
                                    if (op == static_cast<std::uint8_t>(Op::Message)) {
                                      Message m;
                                      if (!parse_message(p, n, m)) return false;
                                      msgs.emplace_back(m.channel_id, m.log_time);
                                    } else if (op == static_cast<std::uint8_t>(Op::Schema)) {
                                      Schema s;
                                      if (!parse_schema(p, n, s)) return false;
                                      schemas.push_back(std::move(s));
                                    } else if (op == static_cast<std::uint8_t>(Op::Channel)) {
                                      Channel c;
                                      if (!parse_channel(p, n, c)) return false;
                                      channels.push_back(std::move(c));
                                    }
                                    return true;
                                  });
  if (!ok) {
    why = "the records inside do not parse";
    return false;
  }
  for (auto& s : schemas)
    if (s.id != 0) r_.schemas_.emplace(s.id, std::move(s));
  for (auto& c : channels) r_.channels_.emplace(c.id, std::move(c));
  for (const auto& [c, t] : msgs) count(c, t);
  kept_messages_ += msgs.size();
  index(offset, length, h, msgs);
  ++good_chunks_;
  return true;
}

void McapReader::Recovery::index(std::uint64_t offset, std::uint64_t length, const ChunkHeader& h,
                                 const Stamps& msgs) {
  ChunkIndex ci;
  // The time range the messages really span: the cursor orders and seeks by it.
  ci.message_start_time = msgs.empty() ? h.message_start_time : msgs.front().second;
  ci.message_end_time = msgs.empty() ? h.message_end_time : msgs.front().second;
  for (const auto& [c, t] : msgs) {
    ci.message_start_time = std::min(ci.message_start_time, t);
    ci.message_end_time = std::max(ci.message_end_time, t);
  }
  ci.chunk_start_offset = offset;
  ci.chunk_length = length;
  ci.compression = h.compression;
  ci.compressed_size = h.records_size;
  ci.uncompressed_size = h.uncompressed_size;
  r_.chunks_.push_back(std::move(ci));
}

/// Walks the records from the leading magic to the Footer, or to where the file can no longer
/// be framed (then reported as truncated), handing each record to the handler by kind.
class McapReader::Scan {
 public:
  Scan(McapReader& r, ScanHandler& h, std::vector<Issue>& found) : r_(r), h_(h), found_(found) {}
  void run();

 private:
  bool frame(std::uint8_t& op, std::uint64_t& len);  // false: truncation_ says why the walk ends
  bool dispatch(std::uint8_t op, const std::uint8_t* p, std::size_t n, std::uint64_t next);  // false: Footer
  void check(bool well_formed, std::uint8_t op);
  void chunk(const std::uint8_t* p, std::size_t n);
  void data_end(std::uint8_t op, const std::uint8_t* p, std::size_t n);
  void footer(std::uint64_t next);
  void bad(IssueKind kind, std::uint64_t at, std::string text) {
    found_.push_back({kind, at, std::move(text)});
  }

  McapReader& r_;
  ScanHandler& h_;
  std::vector<Issue>& found_;
  Crc32 crc_;              // of the data section so far
  bool crc_known_ = true;  // false once a record was skipped unread
  bool in_data_ = true;    // before Data End
  std::uint64_t pos_ = kMagicSize;
  std::uint32_t ordinal_ = 0;  // chunks so far
  std::string truncation_;     // what was cut off, if anything
  ByteBuffer rec_, records_;
};

void McapReader::Scan::run() {
  std::uint8_t magic[kMagicSize];
  if (r_.src_->read(0, kMagicSize, magic)) crc_.update(magic, kMagicSize);
  for (;;) {
    std::uint8_t op = 0;
    std::uint64_t len = 0;
    if (!frame(op, len)) break;
    const std::uint64_t next = pos_ + kRecordPrefix + len;
    if (len > r_.options_.max_chunk_bytes) {
      bad(IssueKind::BadRecord, pos_,
          "the " + op_name(op) + " record at offset " + std::to_string(pos_) + " is " + std::to_string(len) +
              " bytes, above the reader's limit; skipped");
      if (in_data_) crc_known_ = false;
      pos_ = next;
      continue;
    }
    rec_.resize(static_cast<std::size_t>(kRecordPrefix + len));
    if (!r_.src_->read(pos_, rec_.size(), rec_.data())) {
      truncation_ = "it cannot be read past offset " + std::to_string(pos_);
      break;
    }
    if (in_data_ && op != static_cast<std::uint8_t>(Op::DataEnd)) crc_.update(rec_.data(), rec_.size());
    if (!dispatch(op, rec_.data() + kRecordPrefix, static_cast<std::size_t>(len), next)) break;
    pos_ = next;
  }
  if (!truncation_.empty()) bad(IssueKind::Truncated, pos_, "truncated: " + truncation_ + h_.kept());
}

bool McapReader::Scan::frame(std::uint8_t& op, std::uint64_t& len) {
  const std::uint64_t size = r_.size_;
  if (pos_ == size) {
    truncation_ = in_data_
                      ? "it ends at byte " + std::to_string(pos_) +
                            " with no Data End, summary or footer (the recorder did not finish, or the "
                            "file was cut short)"
                      : "it ends at byte " + std::to_string(pos_) + " inside the summary, before the footer";
    return false;
  }
  if (size - pos_ < kRecordPrefix) {
    truncation_ = "it ends at byte " + std::to_string(size) + " inside the header of a record at offset " +
                  std::to_string(pos_);
    return false;
  }
  std::uint8_t prefix[kRecordPrefix];
  if (!r_.src_->read(pos_, kRecordPrefix, prefix)) {
    truncation_ = "it cannot be read past offset " + std::to_string(pos_);
    return false;
  }
  op = prefix[0];
  len = ByteReader(prefix + 1, 8).u64();
  const std::uint64_t left = size - pos_ - kRecordPrefix;
  if (len <= left) return true;
  if (len > size)
    truncation_ = "a " + op_name(op) + " record at offset " + std::to_string(pos_) + " declares " +
                  std::to_string(len) + " bytes, more than the whole file (" + std::to_string(size) +
                  " bytes): its length is corrupt, so nothing after it can be read";
  else
    truncation_ = "it ends at byte " + std::to_string(size) + " inside a " + op_name(op) +
                  " record at offset " + std::to_string(pos_) + " that declares " + std::to_string(len) +
                  " bytes (" + std::to_string(left) + " present)";
  if (!in_data_) truncation_ += "; this is in the summary, the data section is complete";
  return false;
}

bool McapReader::Scan::dispatch(std::uint8_t op, const std::uint8_t* p, std::size_t n, std::uint64_t next) {
  switch (static_cast<Op>(op)) {
    case Op::Header: check(h_.header(p, n), op); break;
    case Op::Schema:
      if (in_data_) check(h_.schema(p, n), op);
      break;
    case Op::Channel:
      if (in_data_) check(h_.channel(p, n), op);
      break;
    case Op::Message:
      if (in_data_) check(h_.message(pos_, kRecordPrefix + n, p, n), op);
      break;
    case Op::Chunk:
      if (in_data_) chunk(p, n);
      break;
    case Op::Metadata:
      if (in_data_) check(h_.metadata(p, n), op);
      break;
    case Op::Attachment:
      if (in_data_) h_.attachment();
      break;
    case Op::DataEnd:
      if (in_data_) data_end(op, p, n);
      break;
    case Op::Footer: footer(next); return false;
    default: break;  // indexes, summary records, unknown opcodes: skipped
  }
  return true;
}

void McapReader::Scan::check(bool well_formed, std::uint8_t op) {
  if (!well_formed)
    bad(IssueKind::BadRecord, pos_,
        "the " + op_name(op) + " record at offset " + std::to_string(pos_) + " is malformed; skipped");
}

void McapReader::Scan::chunk(const std::uint8_t* p, std::size_t n) {
  ++ordinal_;
  ChunkHeader h;
  std::string why;
  if (r_.decode_chunk(p, n, records_, h, why) && h_.chunk(pos_, rec_.size(), h, records_, why)) return;
  h_.bad_chunk(pos_);
  bad(IssueKind::BadChunk, pos_,
      "chunk " + std::to_string(ordinal_) + " at offset " + std::to_string(pos_) + ": " + why +
          "; its messages are skipped");
}

void McapReader::Scan::data_end(std::uint8_t op, const std::uint8_t* p, std::size_t n) {
  std::uint32_t stored = 0;
  if (!parse_data_end(p, n, stored)) {
    check(false, op);
  } else if (stored != 0 && crc_known_ && r_.options_.check_crcs && stored != crc_.value()) {
    bad(IssueKind::BadDataCrc, pos_,
        "data section CRC mismatch: Data End says " + crc_text(stored) + ", the bytes give " +
            crc_text(crc_.value()));
  }
  in_data_ = false;
}

void McapReader::Scan::footer(std::uint64_t next) {
  std::uint8_t m[kMagicSize];
  if (r_.size_ - next < kMagicSize)
    truncation_ = "it ends at byte " + std::to_string(r_.size_) + " inside the trailing magic";
  else if (!r_.src_->read(next, kMagicSize, m) || std::memcmp(m, kMagic, kMagicSize) != 0)
    bad(IssueKind::BadRecord, next, "the bytes after the Footer are not the MCAP magic");
}

void McapReader::recover(std::vector<Issue>& found) {
  Recovery keep(*this);
  Scan(*this, keep, found).run();
  keep.finish();
}

void McapReader::check_records(std::vector<Issue>& found) {
  ScanHandler check;
  Scan(*this, check, found).run();
}

}  // namespace cohort::record
