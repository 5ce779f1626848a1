// McapWriter: writes an MCAP file (https://mcap.dev/spec) with chunks, indexes and a summary.
//
// Layout: magic, Header, then the data section: Schema, Channel and Metadata records outside
// chunks as they are added (so a lost chunk never hides a channel), Chunk records each followed
// by one Message Index per channel in it, Data End with the data-section CRC. Then the summary
// (Schemas, Channels, Statistics, Metadata Indexes, Chunk Indexes), one Summary Offset per group,
// the Footer with the summary CRC, and the magic again.
//
// Calls are not thread-safe: one thread writes. With `compression_threads` > 0, full chunks are
// compressed on threads of the writer's own (several chunks at once) while the caller fills the
// next one, and written in order: compression is most of the cost of recording, and the file is
// the same byte for byte whatever the number of threads.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <exception>
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "framework/core/msg_type.h"
#include "framework/record/byte_buffer.h"
#include "framework/record/compression.h"
#include "framework/record/crc32.h"
#include "framework/record/mcap_records.h"

namespace cohort::record {

/// An I/O failure on a recording, with the file name and the system's reason.
class RecordError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// cohort's version, as stored in recordings ("0.1.0").
const char* cohort_version();

struct WriterOptions {
  Compression compression = Compression::Zstd;
  int zstd_level = 3;                 ///< 1 (fastest) .. 19 (smallest)
  std::size_t chunk_size = 1u << 20;  ///< a chunk is written once its records reach this [bytes]
  /// A chunk spans at most this much log time [ns] (0: no limit). Bounds what a crash loses at
  /// low data rates, and depends only on the messages, so simulated runs stay byte-identical.
  std::uint64_t chunk_duration_ns = 1'000'000'000;
  int compression_threads = 0;  ///< threads compressing and writing chunks; 0: the caller's
  std::string profile;          ///< MCAP profile; "" is none
  std::string library;          ///< Header library; "" means "cohort <version>"
};

class McapWriter {
 public:
  /// Creates (or truncates) path and writes the magic and Header. Throws RecordError.
  McapWriter(const std::string& path, WriterOptions options = {});
  /// Finishes the file if finish() was not called; errors are lost then, so call finish().
  ~McapWriter();
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;

  /// Adds a schema; returns its id (from 1).
  std::uint16_t add_schema(const std::string& name, const std::string& encoding, const std::string& data);
  /// Adds a channel on schema_id (0: none); returns its id (from 1). Channels may be added at any
  /// time before their first message.
  std::uint16_t add_channel(std::uint16_t schema_id, const std::string& topic,
                            const std::string& message_encoding,
                            const std::map<std::string, std::string>& metadata = {});
  /// Adds a channel for a cohort message type: schema encoding `omgidl` holding type->idl(),
  /// message encoding `cdr`; channels of the same type share one schema.
  std::uint16_t add_channel(const std::string& topic, const MsgType* type);

  /// Appends a message of n bytes on channel (its sequence number counts from 0 per channel).
  /// log_time and publish_time are [ns]. Throws std::invalid_argument for an unknown channel and
  /// RecordError when writing a full chunk fails.
  void write(std::uint16_t channel, std::uint64_t log_time, std::uint64_t publish_time, const void* data,
             std::size_t n);
  /// Adds a Metadata record (indexed in the summary).
  void add_metadata(const Metadata& m);

  /// Writes the open chunk and everything pending to the file now (waiting for the compression
  /// threads): a crash after this loses nothing written before it.
  void flush();
  /// Closes the file: last chunk, Data End, summary, footer. Idempotent. Throws RecordError.
  void finish();
  bool finished() const { return finished_; }

  const std::string& path() const { return path_; }
  /// Statistics of everything written so far (as the summary will hold them); chunk_count is
  /// exact after flush() when compressing on threads.
  const Statistics& statistics() const;
  /// Chunk indexes of the chunks in the file, in file order. With compression threads call this
  /// only after flush() or finish().
  const std::vector<ChunkIndex>& chunk_indexes() const { return chunk_indexes_; }
  /// The file offset the next record goes to. With compression threads: only after flush().
  std::uint64_t position() const { return file_pos_ + out_.size() + pending_.size(); }
  /// Uncompressed bytes in the chunk being built.
  std::size_t open_chunk_bytes() const { return chunk_.records.size(); }

 private:
  struct ChannelState {
    Channel channel;
    std::uint32_t next_sequence = 0;
    std::uint64_t count = 0;  // messages written
    std::size_t slot = 0;     // index into chunk_.indexes while the channel is in the open chunk, +1
  };
  // A unit of output, written in order: the records that go before a chunk, then the chunk.
  struct Job {
    ByteBuffer prefix;   // records outside chunks (schemas, channels, metadata)
    ByteBuffer records;  // the chunk's uncompressed records; empty: no chunk
    std::uint64_t start_time = 0, end_time = 0;
    // Message Index entries (log_time, offset in records) per channel, in first-message order.
    std::vector<std::pair<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>>> indexes;
    std::size_t used_indexes = 0;  // entries of `indexes` in use (the rest are kept for reuse)
    std::uint64_t seq = 0;         // jobs are written in this order
    ByteBuffer encoded;            // the Chunk record and its Message Indexes
    ChunkIndex index;              // offsets relative to the chunk's start until written
  };

  void close_chunk();
  void submit(bool with_chunk);
  void wait_idle();
  void encode(Job& job, Compressor& c) const;  // compresses: any thread, several jobs at once
  void put(Job& job);                          // writes: one job at a time, in seq order
  void run_worker(std::size_t k);
  void flush_out(bool data_section);
  void write_all(const std::uint8_t* p, std::size_t n);
  [[noreturn]] void fail(const std::string& what) const;

  std::string path_;
  WriterOptions options_;
  bool finished_ = false;

  // Caller's side.
  std::vector<Schema> schemas_;                        // id = index + 1
  std::map<std::string, std::uint16_t> type_schemas_;  // message type name -> schema id
  std::vector<ChannelState> channels_;                 // id = index + 1
  std::vector<MetadataIndex> metadata_indexes_;
  mutable Statistics stats_;  // channel_message_counts and chunk_count filled in by statistics()
  ByteBuffer pending_;        // records outside chunks not yet handed on
  Job chunk_;                 // the chunk being built

  // Output side: owned by the worker whose turn it is while jobs are in flight, else the caller.
  int fd_ = -1;
  std::uint64_t file_pos_ = 0;  // bytes already handed to the OS
  ByteBuffer out_;              // bytes about to be written
  Crc32 data_crc_;              // over every data-section byte written so far
  std::vector<ChunkIndex> chunk_indexes_;
  std::vector<std::unique_ptr<Compressor>> compressors_;  // one per worker (or one for the caller)

  // Compression threads.
  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable work_cv_, turn_cv_, idle_cv_;
  std::deque<Job> queue_;   // jobs not yet taken by a worker, in order
  std::vector<Job> spare_;  // written jobs, kept so their buffers are reused
  std::size_t busy_ = 0;    // jobs taken by workers and not yet written
  std::uint64_t next_seq_ = 0, next_put_ = 0;
  bool stop_ = false;
  std::exception_ptr error_;  // the first failure of a worker
};

}  // namespace cohort::record
