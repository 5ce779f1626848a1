#include "framework/record/mcap_reader.h"

namespace cohort::record {

MessageCursor::MessageCursor(McapReader* reader, ReadOptions options, std::vector<Block> blocks)
    : reader_(reader), options_(std::move(options)), blocks_(std::move(blocks)) {
  if (!options_.channels.empty()) {
    channel_wanted_.assign(0x10000, false);
    for (std::uint16_t c : options_.channels) channel_wanted_[c] = true;
  }
}

bool MessageCursor::wanted(std::uint16_t channel, std::uint64_t t) const {
  if (t < options_.start || t > options_.end) return false;
  return channel_wanted_.empty() || channel_wanted_[channel];
}

const Message* MessageCursor::next() {
  // A block may hold messages earlier than the earliest pending one only if it starts no later.
  while (next_block_ < blocks_.size() &&
         (pending_.empty() || blocks_[next_block_].start <= pending_.top().log_time))
    load(next_block_++);
  if (pending_.empty()) {
    current_buffer_.reset();
    return nullptr;
  }
  Pending p = pending_.top();
  pending_.pop();
  current_buffer_ = std::move(p.buffer);
  parse_message(current_buffer_->data() + p.at, p.len, current_);
  return &current_;
}

void MessageCursor::load(std::size_t b) {
  const Block& block = blocks_[b];
  if (block.end < options_.start || block.start > options_.end) return;
  auto buf = std::make_shared<ByteBuffer>();
  if (block.chunk) {
    ChunkHeader h;
    std::string why;
    if (!reader_->load_chunk(block.offset, block.length, *buf, h, why)) {
      reader_->report_bad_chunk(block.offset, block.ordinal, why);
      return;
    }
    std::vector<Pending> found;
    std::uint64_t k = 0;
    const bool ok = for_each_record(
        buf->data(), buf->size(), [&](std::uint8_t op, const std::uint8_t* p, std::size_t n, std::size_t) {
          if (op != static_cast<std::uint8_t>(Op::Message)) return true;
          Message m;
          if (!parse_message(p, n, m)) return false;
          if (wanted(m.channel_id, m.log_time))
            found.push_back(
                {m.log_time, block.offset, k, nullptr, static_cast<std::size_t>(p - buf->data()), n});
          ++k;
          return true;
        });
    if (!ok) {
      reader_->report_bad_chunk(block.offset, block.ordinal, "the records inside do not parse");
      return;
    }
    std::shared_ptr<const ByteBuffer> shared = std::move(buf);
    for (auto& p : found) {
      p.buffer = shared;
      pending_.push(std::move(p));
    }
    return;
  }
  // A message record outside chunks, found and checked by the scan.
  if (block.length < kMessageOverhead || block.length > reader_->options_.max_chunk_bytes) return;
  const std::size_t n = static_cast<std::size_t>(block.length) - kRecordPrefix;
  buf->resize(static_cast<std::size_t>(block.length));
  if (!reader_->src_->read(block.offset, buf->size(), buf->data())) return;
  Message m;
  if (!parse_message(buf->data() + kRecordPrefix, n, m) || !wanted(m.channel_id, m.log_time)) return;
  pending_.push({m.log_time, block.offset, 0, std::move(buf), kRecordPrefix, n});
}

}  // namespace cohort::record
