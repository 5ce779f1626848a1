// Recorder: records messages to an MCAP file from a background thread.
//
// push() copies the message into a bounded queue and returns at once; a writer thread encodes,
// chunks, compresses and writes. When the queue is full the message is dropped and counted for
// its channel: the control loop is never held up by the disk. finish() drains the queue and
// closes the file properly (the CLI calls it on SIGINT and SIGTERM too).
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "framework/core/msg_type.h"
#include "framework/record/byte_ring.h"
#include "framework/record/mcap_writer.h"

namespace cohort::record {

/// Where a message is turned into CDR bytes. Caller (the default) sustains more messages per
/// second: with Writer the writer thread encodes as well as chunks, and lz4 already takes most of
/// its time. A push costs the caller about the same either way, because encoding sizes the
/// message once and copies its fields into place, about as cheap as copying the struct.
/// BM_RecorderThroughput in record_bench measures both (argument encode_in_caller).
enum class EncodeIn {
  Writer,  ///< push() copies the struct; the writer thread encodes (cheapest push)
  Caller,  ///< push() encodes and queues the bytes (faster overall; less queue for sparse structs)
};

struct RecorderOptions {
  WriterOptions writer = [] {
    WriterOptions w;
    w.compression = Compression::Lz4;  // fast enough to keep up with any control loop
    w.compression_threads = 2;         // chunks compress (two at a time) while the next one fills
    return w;
  }();
  std::size_t queue_bytes = 16u << 20;  ///< queue capacity [bytes]; a full queue drops messages
  EncodeIn encode_in = EncodeIn::Caller;
  /// A chunk open longer than this wall time is written [s]; 0: never. Off by default because it
  /// makes chunk boundaries depend on timing (simulated runs are byte-identical without it);
  /// writer.chunk_duration_ns already bounds chunks by log time. Useful on a wall clock when
  /// messages are sparse.
  double max_chunk_age_s = 0;
  std::vector<Metadata> metadata;  ///< Metadata records written at the start
};

/// What happened to one channel's messages.
struct ChannelCounts {
  std::uint16_t id = 0;
  std::string topic;
  std::uint64_t written = 0;  ///< messages in the file
  std::uint64_t dropped = 0;  ///< messages lost to a full queue or a write error
};

struct RecordSummary {
  std::string path;
  std::vector<ChannelCounts> channels;  ///< by channel id
  std::uint64_t written = 0;
  std::uint64_t dropped = 0;
  std::uint64_t bytes = 0;  ///< file size [bytes]
  std::string error;        ///< empty unless writing failed (then the file may be incomplete)
  bool ok() const { return error.empty(); }
};

class Recorder {
 public:
  /// Creates path and starts the writer thread. Throws RecordError if the file cannot be created.
  Recorder(const std::string& path, RecorderOptions options = {});
  /// Calls finish().
  ~Recorder();
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  /// Adds a channel for messages of `type` on `topic`; returns its id. Thread-safe, any time.
  std::uint16_t add_channel(const std::string& topic, const MsgType* type);
  /// Queues *msg (of the channel's type) logged at log_time_ns (>= 0) [ns]. Never blocks.
  /// Returns false when the message was dropped (queue full, unknown channel, or finished);
  /// drops are counted per channel.
  bool push(std::uint16_t id, std::int64_t log_time_ns, const void* msg);
  /// As push(), but a full queue is not counted as a drop: for callers that retry (benchmarks).
  bool try_push(std::uint16_t id, std::int64_t log_time_ns, const void* msg);
  /// Messages of channel `id` dropped so far (0 for an unknown id). Thread-safe.
  std::uint64_t dropped(std::uint16_t id) const;
  /// Queues a Metadata record. Thread-safe.
  void add_metadata(const Metadata& m);

  /// Drains the queue, writes the summary and closes the file; returns the counts. Idempotent.
  RecordSummary finish();

 private:
  struct Slot {  // one channel, as producers see it
    std::string topic;
    const MsgType* type = nullptr;
    std::atomic<std::uint64_t> dropped{0};
    std::uint64_t written = 0;    // writer thread only
    std::uint16_t writer_id = 0;  // writer thread only: the McapWriter channel
  };
  static constexpr std::size_t kBlock = 256;  // channel slots are allocated in blocks of this many

  Slot* slot(std::uint16_t id) const;
  bool enqueue(std::uint16_t id, std::int64_t log_time_ns, const void* msg, bool count_full);
  void run();
  void apply_commands();
  void handle(const RingEntry& e, const std::uint8_t* payload);

  RecorderOptions options_;
  std::unique_ptr<McapWriter> writer_;
  ByteRing ring_;

  std::mutex channels_mutex_;                          // serialises add_channel
  std::atomic<std::uint32_t> channel_count_{0};        // ids 1..channel_count_ are valid
  std::unique_ptr<std::atomic<Slot*>[]> blocks_;       // 256 blocks of kBlock slots
  std::vector<std::unique_ptr<Slot[]>> owned_blocks_;  // guarded by channels_mutex_

  std::mutex commands_mutex_;
  std::vector<std::uint16_t> new_channels_;  // added, not yet known to the writer
  std::vector<Metadata> new_metadata_;

  std::atomic<bool> stop_{false};
  std::string error_;                  // writer thread, read after join
  std::vector<std::uint8_t> scratch_;  // writer thread: CDR bytes
  std::chrono::steady_clock::time_point chunk_opened_{};
  bool chunk_open_ = false;
  std::thread thread_;
  bool finished_ = false;
  RecordSummary summary_;
};

}  // namespace cohort::record
