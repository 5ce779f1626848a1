// MCAP records (https://mcap.dev/spec) as plain structs, with their encoding and decoding.
// Writer and reader share these so both sides agree on every field by construction.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>

#include "framework/record/byte_buffer.h"

namespace cohort::record {

/// The 8 bytes an MCAP file starts and ends with; byte 5 ('0') is the major version.
inline constexpr std::uint8_t kMagic[8] = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};
inline constexpr std::size_t kMagicSize = 8;
/// opcode + uint64 content length in front of every record [bytes].
inline constexpr std::size_t kRecordPrefix = 9;
/// Footer record (prefix + 20 bytes of content) plus the trailing magic [bytes].
inline constexpr std::size_t kFooterAndMagic = kRecordPrefix + 20 + kMagicSize;
/// Message record prefix and fixed fields before the data [bytes].
inline constexpr std::size_t kMessageOverhead = kRecordPrefix + 2 + 4 + 8 + 8;

enum class Op : std::uint8_t {
  Header = 0x01,
  Footer = 0x02,
  Schema = 0x03,
  Channel = 0x04,
  Message = 0x05,
  Chunk = 0x06,
  MessageIndex = 0x07,
  ChunkIndex = 0x08,
  Attachment = 0x09,
  AttachmentIndex = 0x0A,
  Statistics = 0x0B,
  Metadata = 0x0C,
  MetadataIndex = 0x0D,
  SummaryOffset = 0x0E,
  DataEnd = 0x0F,
};

/// The record's name as the spec spells it ("Chunk", "Data End"), or "opcode 0xNN".
std::string op_name(std::uint8_t op);

struct Header {
  std::string profile;  ///< "" (no well-known profile)
  std::string library;  ///< the writing library and its version, e.g. "cohort 0.1.0"
};

struct Footer {
  std::uint64_t summary_start = 0;         ///< file offset of the summary section, 0 if none
  std::uint64_t summary_offset_start = 0;  ///< file offset of the summary offset section, 0 if none
  std::uint32_t summary_crc = 0;           ///< CRC-32 from summary_start through summary_offset_start
};

struct Schema {
  std::uint16_t id = 0;  ///< never 0
  std::string name;      ///< the message type name, e.g. "cohort::msgs::Pose2"
  std::string encoding;  ///< "omgidl" for cohort messages
  std::string data;      ///< the schema text
};

struct Channel {
  std::uint16_t id = 0;
  std::uint16_t schema_id = 0;  ///< 0: no schema
  std::string topic;
  std::string message_encoding;  ///< "cdr" for cohort messages
  std::map<std::string, std::string> metadata;
};

/// A Message record; `data` points into the buffer it was parsed from.
struct Message {
  std::uint16_t channel_id = 0;
  std::uint32_t sequence = 0;      ///< per-channel counter from 0
  std::uint64_t log_time = 0;      ///< when it was recorded [ns]
  std::uint64_t publish_time = 0;  ///< when it was published [ns]
  const std::uint8_t* data = nullptr;
  std::size_t size = 0;  ///< [bytes]
};

/// A Chunk record's fields; `records` points into the buffer it was parsed from.
struct ChunkHeader {
  std::uint64_t message_start_time = 0;  ///< earliest log_time inside [ns]
  std::uint64_t message_end_time = 0;    ///< latest log_time inside [ns]
  std::uint64_t uncompressed_size = 0;   ///< [bytes]
  std::uint32_t uncompressed_crc = 0;    ///< 0: not checked
  std::string compression;               ///< "", "lz4" or "zstd"
  const std::uint8_t* records = nullptr;
  std::uint64_t records_size = 0;  ///< compressed size [bytes]
};

struct ChunkIndex {
  std::uint64_t message_start_time = 0;                          ///< [ns]
  std::uint64_t message_end_time = 0;                            ///< [ns]
  std::uint64_t chunk_start_offset = 0;                          ///< file offset of the Chunk record
  std::uint64_t chunk_length = 0;                                ///< whole record, prefix included [bytes]
  std::map<std::uint16_t, std::uint64_t> message_index_offsets;  ///< channel -> file offset
  std::uint64_t message_index_length = 0;                        ///< [bytes]
  std::string compression;
  std::uint64_t compressed_size = 0;    ///< [bytes]
  std::uint64_t uncompressed_size = 0;  ///< [bytes]
};

struct Statistics {
  std::uint64_t message_count = 0;
  std::uint16_t schema_count = 0;
  std::uint32_t channel_count = 0;
  std::uint32_t attachment_count = 0;
  std::uint32_t metadata_count = 0;
  std::uint32_t chunk_count = 0;
  std::uint64_t message_start_time = 0;  ///< [ns], 0 without messages
  std::uint64_t message_end_time = 0;    ///< [ns], 0 without messages
  std::map<std::uint16_t, std::uint64_t> channel_message_counts;
};

struct Metadata {
  std::string name;
  std::map<std::string, std::string> entries;
};

struct MetadataIndex {
  std::uint64_t offset = 0;  ///< file offset of the Metadata record
  std::uint64_t length = 0;  ///< whole record [bytes]
  std::string name;
};

struct SummaryOffset {
  std::uint8_t group_opcode = 0;
  std::uint64_t group_start = 0;   ///< file offset
  std::uint64_t group_length = 0;  ///< [bytes]
};

// Encoding: each appends one whole record (prefix included) and returns its length [bytes].
std::size_t write_header(ByteBuffer& b, const Header& r);
std::size_t write_footer(ByteBuffer& b, const Footer& r);
std::size_t write_schema(ByteBuffer& b, const Schema& r);
std::size_t write_channel(ByteBuffer& b, const Channel& r);
std::size_t write_chunk_index(ByteBuffer& b, const ChunkIndex& r);
std::size_t write_statistics(ByteBuffer& b, const Statistics& r);
std::size_t write_metadata(ByteBuffer& b, const Metadata& r);
std::size_t write_metadata_index(ByteBuffer& b, const MetadataIndex& r);
std::size_t write_summary_offset(ByteBuffer& b, const SummaryOffset& r);
std::size_t write_data_end(ByteBuffer& b, std::uint32_t data_section_crc);

/// Appends a Message record; the hot path of recording, so it is inline.
inline void write_message(ByteBuffer& b, std::uint16_t channel, std::uint32_t sequence,
                          std::uint64_t log_time, std::uint64_t publish_time, const void* data,
                          std::size_t n) {
  std::uint8_t* p = b.extend(kMessageOverhead + n);
  const std::uint64_t len = kMessageOverhead - kRecordPrefix + n;
  p[0] = static_cast<std::uint8_t>(Op::Message);
  std::memcpy(p + 1, &len, 8);
  std::memcpy(p + 9, &channel, 2);
  std::memcpy(p + 11, &sequence, 4);
  std::memcpy(p + 15, &log_time, 8);
  std::memcpy(p + 23, &publish_time, 8);
  if (n != 0) std::memcpy(p + kMessageOverhead, data, n);
}

// Decoding: each takes a record's content (after the 9-byte prefix) and returns false when the
// content is shorter than its fields say. Unknown trailing fields are ignored, as the spec asks.
bool parse_header(const std::uint8_t* p, std::size_t n, Header& out);
bool parse_footer(const std::uint8_t* p, std::size_t n, Footer& out);
bool parse_schema(const std::uint8_t* p, std::size_t n, Schema& out);
bool parse_channel(const std::uint8_t* p, std::size_t n, Channel& out);
bool parse_message(const std::uint8_t* p, std::size_t n, Message& out);
bool parse_chunk(const std::uint8_t* p, std::size_t n, ChunkHeader& out);
bool parse_chunk_index(const std::uint8_t* p, std::size_t n, ChunkIndex& out);
bool parse_statistics(const std::uint8_t* p, std::size_t n, Statistics& out);
bool parse_metadata(const std::uint8_t* p, std::size_t n, Metadata& out);
bool parse_metadata_index(const std::uint8_t* p, std::size_t n, MetadataIndex& out);
bool parse_summary_offset(const std::uint8_t* p, std::size_t n, SummaryOffset& out);
bool parse_data_end(const std::uint8_t* p, std::size_t n, std::uint32_t& data_section_crc);

/// Calls f(opcode, content, content_size, record_offset) for every record in n bytes at p (a
/// chunk's records); f returns false to stop. Returns false if f stopped or the bytes do not split
/// exactly into whole records.
template <class F>
bool for_each_record(const std::uint8_t* p, std::size_t n, F&& f) {
  std::size_t at = 0;
  while (at < n) {
    if (n - at < kRecordPrefix) return false;
    std::uint64_t len = 0;
    std::memcpy(&len, p + at + 1, 8);
    if (len > n - at - kRecordPrefix) return false;
    if (!f(p[at], p + at + kRecordPrefix, static_cast<std::size_t>(len), at)) return false;
    at += kRecordPrefix + static_cast<std::size_t>(len);
  }
  return true;
}

}  // namespace cohort::record
