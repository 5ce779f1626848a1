#include "framework/record/mcap_records.h"

#include <cstdio>

namespace cohort::record {
namespace {

// Starts a record whose length is patched by end(); returns where the record starts.
std::size_t begin(ByteBuffer& b, Op op) {
  const std::size_t at = b.size();
  b.u8(static_cast<std::uint8_t>(op));
  b.u64(0);
  return at;
}

std::size_t end(ByteBuffer& b, std::size_t at) {
  const std::size_t total = b.size() - at;
  b.patch_u64(at + 1, total - kRecordPrefix);
  return total;
}

}  // namespace

std::string op_name(std::uint8_t op) {
  static const char* const names[] = {
      nullptr,    "Header",         "Footer",         "Schema",     "Channel",          "Message",
      "Chunk",    "Message Index",  "Chunk Index",    "Attachment", "Attachment Index", "Statistics",
      "Metadata", "Metadata Index", "Summary Offset", "Data End"};
  if (op >= 1 && op <= 0x0F) return names[op];
  char buf[24];
  std::snprintf(buf, sizeof buf, "opcode 0x%02X", op);
  return buf;
}

std::size_t write_header(ByteBuffer& b, const Header& r) {
  const std::size_t at = begin(b, Op::Header);
  b.str(r.profile);
  b.str(r.library);
  return end(b, at);
}

std::size_t write_footer(ByteBuffer& b, const Footer& r) {
  const std::size_t at = begin(b, Op::Footer);
  b.u64(r.summary_start);
  b.u64(r.summary_offset_start);
  b.u32(r.summary_crc);
  return end(b, at);
}

std::size_t write_schema(ByteBuffer& b, const Schema& r) {
  const std::size_t at = begin(b, Op::Schema);
  b.u16(r.id);
  b.str(r.name);
  b.str(r.encoding);
  b.str(r.data);
  return end(b, at);
}

std::size_t write_channel(ByteBuffer& b, const Channel& r) {
  const std::size_t at = begin(b, Op::Channel);
  b.u16(r.id);
  b.u16(r.schema_id);
  b.str(r.topic);
  b.str(r.message_encoding);
  b.string_map(r.metadata);
  return end(b, at);
}

std::size_t write_chunk_index(ByteBuffer& b, const ChunkIndex& r) {
  const std::size_t at = begin(b, Op::ChunkIndex);
  b.u64(r.message_start_time);
  b.u64(r.message_end_time);
  b.u64(r.chunk_start_offset);
  b.u64(r.chunk_length);
  b.u32(static_cast<std::uint32_t>(r.message_index_offsets.size() * 10));
  for (const auto& [channel, offset] : r.message_index_offsets) {
    b.u16(channel);
    b.u64(offset);
  }
  b.u64(r.message_index_length);
  b.str(r.compression);
  b.u64(r.compressed_size);
  b.u64(r.uncompressed_size);
  return end(b, at);
}

std::size_t write_statistics(ByteBuffer& b, const Statistics& r) {
  const std::size_t at = begin(b, Op::Statistics);
  b.u64(r.message_count);
  b.u16(r.schema_count);
  b.u32(r.channel_count);
  b.u32(r.attachment_count);
  b.u32(r.metadata_count);
  b.u32(r.chunk_count);
  b.u64(r.message_start_time);
  b.u64(r.message_end_time);
  b.u32(static_cast<std::uint32_t>(r.channel_message_counts.size() * 10));
  for (const auto& [channel, count] : r.channel_message_counts) {
    b.u16(channel);
    b.u64(count);
  }
  return end(b, at);
}

std::size_t write_metadata(ByteBuffer& b, const Metadata& r) {
  const std::size_t at = begin(b, Op::Metadata);
  b.str(r.name);
  b.string_map(r.entries);
  return end(b, at);
}

std::size_t write_metadata_index(ByteBuffer& b, const MetadataIndex& r) {
  const std::size_t at = begin(b, Op::MetadataIndex);
  b.u64(r.offset);
  b.u64(r.length);
  b.str(r.name);
  return end(b, at);
}

std::size_t write_summary_offset(ByteBuffer& b, const SummaryOffset& r) {
  const std::size_t at = begin(b, Op::SummaryOffset);
  b.u8(r.group_opcode);
  b.u64(r.group_start);
  b.u64(r.group_length);
  return end(b, at);
}

std::size_t write_data_end(ByteBuffer& b, std::uint32_t data_section_crc) {
  const std::size_t at = begin(b, Op::DataEnd);
  b.u32(data_section_crc);
  return end(b, at);
}

bool parse_header(const std::uint8_t* p, std::size_t n, Header& out) {
  ByteReader r(p, n);
  out.profile = r.str();
  out.library = r.str();
  return r.ok();
}

bool parse_footer(const std::uint8_t* p, std::size_t n, Footer& out) {
  ByteReader r(p, n);
  out.summary_start = r.u64();
  out.summary_offset_start = r.u64();
  out.summary_crc = r.u32();
  return r.ok();
}

bool parse_schema(const std::uint8_t* p, std::size_t n, Schema& out) {
  ByteReader r(p, n);
  out.id = r.u16();
  out.name = r.str();
  out.encoding = r.str();
  out.data = r.str();
  return r.ok();
}

bool parse_channel(const std::uint8_t* p, std::size_t n, Channel& out) {
  ByteReader r(p, n);
  out.id = r.u16();
  out.schema_id = r.u16();
  out.topic = r.str();
  out.message_encoding = r.str();
  out.metadata = r.string_map();
  return r.ok();
}

bool parse_message(const std::uint8_t* p, std::size_t n, Message& out) {
  ByteReader r(p, n);
  out.channel_id = r.u16();
  out.sequence = r.u32();
  out.log_time = r.u64();
  out.publish_time = r.u64();
  out.size = r.left();
  out.data = r.here();
  return r.ok();
}

bool parse_chunk(const std::uint8_t* p, std::size_t n, ChunkHeader& out) {
  ByteReader r(p, n);
  out.message_start_time = r.u64();
  out.message_end_time = r.u64();
  out.uncompressed_size = r.u64();
  out.uncompressed_crc = r.u32();
  out.compression = r.str();
  out.records_size = r.u64();
  out.records = r.take(out.records_size);
  return r.ok();
}

namespace {
// Map<uint16, uint64>, used by Chunk Index and Statistics.
std::map<std::uint16_t, std::uint64_t> u16_u64_map(ByteReader& r) {
  std::map<std::uint16_t, std::uint64_t> m;
  const std::uint32_t len = r.u32();
  if (len % 10 != 0) r.fail();
  const std::uint8_t* body = r.take(len);
  if (body == nullptr) return m;
  ByteReader e(body, len);
  while (e.ok() && e.left() >= 10) {
    const std::uint16_t k = e.u16();
    m[k] = e.u64();
  }
  return m;
}
}  // namespace

bool parse_chunk_index(const std::uint8_t* p, std::size_t n, ChunkIndex& out) {
  ByteReader r(p, n);
  out.message_start_time = r.u64();
  out.message_end_time = r.u64();
  out.chunk_start_offset = r.u64();
  out.chunk_length = r.u64();
  out.message_index_offsets = u16_u64_map(r);
  out.message_index_length = r.u64();
  out.compression = r.str();
  out.compressed_size = r.u64();
  out.uncompressed_size = r.u64();
  return r.ok();
}

bool parse_statistics(const std::uint8_t* p, std::size_t n, Statistics& out) {
  ByteReader r(p, n);
  out.message_count = r.u64();
  out.schema_count = r.u16();
  out.channel_count = r.u32();
  out.attachment_count = r.u32();
  out.metadata_count = r.u32();
  out.chunk_count = r.u32();
  out.message_start_time = r.u64();
  out.message_end_time = r.u64();
  out.channel_message_counts = u16_u64_map(r);
  return r.ok();
}

bool parse_metadata(const std::uint8_t* p, std::size_t n, Metadata& out) {
  ByteReader r(p, n);
  out.name = r.str();
  out.entries = r.string_map();
  return r.ok();
}

bool parse_metadata_index(const std::uint8_t* p, std::size_t n, MetadataIndex& out) {
  ByteReader r(p, n);
  out.offset = r.u64();
  out.length = r.u64();
  out.name = r.str();
  return r.ok();
}

bool parse_summary_offset(const std::uint8_t* p, std::size_t n, SummaryOffset& out) {
  ByteReader r(p, n);
  out.group_opcode = r.u8();
  out.group_start = r.u64();
  out.group_length = r.u64();
  return r.ok();
}

bool parse_data_end(const std::uint8_t* p, std::size_t n, std::uint32_t& data_section_crc) {
  ByteReader r(p, n);
  data_section_crc = r.u32();
  return r.ok();
}

}  // namespace cohort::record
