#include "framework/record/mcap_writer.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace cohort::record {

#ifndef COHORT_VERSION
#define COHORT_VERSION "unknown"
#endif

const char* cohort_version() {
  return COHORT_VERSION;
}

namespace {
// Jobs waiting for a worker beyond the ones being compressed: bounds memory to a few chunks.
constexpr std::size_t kQueuedJobs = 2;
}  // namespace

McapWriter::McapWriter(const std::string& path, WriterOptions options)
    : path_(path), options_(std::move(options)) {
  if (options_.chunk_size == 0) options_.chunk_size = 1;
  if (options_.library.empty()) options_.library = std::string("cohort ") + cohort_version();
  if (options_.compression_threads < 0) options_.compression_threads = 0;
  const int contexts = std::max(1, options_.compression_threads);
  for (int k = 0; k < contexts; ++k)
    compressors_.push_back(std::make_unique<Compressor>(options_.compression, options_.zstd_level));
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) fail("cannot create");
  chunk_.records.reserve(options_.chunk_size + 4096);
  out_.bytes(kMagic, kMagicSize);
  write_header(out_, Header{options_.profile, options_.library});
  try {
    flush_out(true);  // a file that exists always starts with a readable Header
  } catch (...) {
    ::close(fd_);
    throw;
  }
  for (int k = 0; k < options_.compression_threads; ++k)
    workers_.emplace_back([this, k] { run_worker(static_cast<std::size_t>(k)); });
}

McapWriter::~McapWriter() {
  try {
    finish();
  } catch (...) {  // NOLINT(bugprone-empty-catch): a destructor must not throw; finish() reports
  }
  if (!workers_.empty()) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    work_cv_.notify_all();
    for (auto& w : workers_) w.join();
    workers_.clear();
  }
  if (fd_ >= 0) ::close(fd_);
}

void McapWriter::fail(const std::string& what) const {
  throw RecordError("recording " + path_ + ": " + what + ": " + std::strerror(errno));
}

std::uint16_t McapWriter::add_schema(const std::string& name, const std::string& encoding,
                                     const std::string& data) {
  if (schemas_.size() >= 0xFFFF) throw std::invalid_argument("recording " + path_ + ": too many schemas");
  Schema s{static_cast<std::uint16_t>(schemas_.size() + 1), name, encoding, data};
  write_schema(pending_, s);
  schemas_.push_back(std::move(s));
  stats_.schema_count = static_cast<std::uint16_t>(schemas_.size());
  return schemas_.back().id;
}

std::uint16_t McapWriter::add_channel(std::uint16_t schema_id, const std::string& topic,
                                      const std::string& message_encoding,
                                      const std::map<std::string, std::string>& metadata) {
  if (channels_.size() >= 0xFFFF) throw std::invalid_argument("recording " + path_ + ": too many channels");
  if (schema_id > schemas_.size())
    throw std::invalid_argument("recording " + path_ + ": channel " + topic + " names schema " +
                                std::to_string(schema_id) + ", which was never added");
  ChannelState c;
  c.channel =
      Channel{static_cast<std::uint16_t>(channels_.size() + 1), schema_id, topic, message_encoding, metadata};
  write_channel(pending_, c.channel);
  channels_.push_back(std::move(c));
  stats_.channel_count = static_cast<std::uint32_t>(channels_.size());
  return channels_.back().channel.id;
}

std::uint16_t McapWriter::add_channel(const std::string& topic, const MsgType* type) {
  if (type == nullptr)
    throw std::invalid_argument("recording " + path_ + ": channel " + topic + " has no type");
  auto it = type_schemas_.find(type->name);
  std::uint16_t schema = 0;
  if (it != type_schemas_.end()) {
    schema = it->second;
  } else {
    schema = add_schema(type->name, "omgidl", type->idl ? type->idl() : std::string());
    type_schemas_.emplace(type->name, schema);
  }
  return add_channel(schema, topic, "cdr");
}

void McapWriter::write(std::uint16_t channel, std::uint64_t log_time, std::uint64_t publish_time,
                       const void* data, std::size_t n) {
  if (channel == 0 || channel > channels_.size())
    throw std::invalid_argument("recording " + path_ + ": message on channel " + std::to_string(channel) +
                                ", which was never added");
  if (finished_) throw std::logic_error("recording " + path_ + ": write after finish()");
  ChannelState& c = channels_[channel - 1];
  if (options_.chunk_duration_ns != 0 && !chunk_.records.empty() &&
      std::max(chunk_.end_time, log_time) - std::min(chunk_.start_time, log_time) >
          options_.chunk_duration_ns)
    close_chunk();
  Job& j = chunk_;
  if (j.records.empty()) {
    j.start_time = log_time;
    j.end_time = log_time;
  } else {
    j.start_time = std::min(j.start_time, log_time);
    j.end_time = std::max(j.end_time, log_time);
  }
  if (c.slot == 0) {
    if (j.used_indexes == j.indexes.size()) j.indexes.emplace_back();
    auto& idx = j.indexes[j.used_indexes++];
    idx.first = channel;
    idx.second.clear();
    c.slot = j.used_indexes;
  }
  j.indexes[c.slot - 1].second.emplace_back(log_time, j.records.size());
  write_message(j.records, channel, c.next_sequence++, log_time, publish_time, data, n);
  ++c.count;

  if (stats_.message_count == 0) {
    stats_.message_start_time = log_time;
    stats_.message_end_time = log_time;
  } else {
    stats_.message_start_time = std::min(stats_.message_start_time, log_time);
    stats_.message_end_time = std::max(stats_.message_end_time, log_time);
  }
  ++stats_.message_count;

  if (j.records.size() >= options_.chunk_size) close_chunk();
}

void McapWriter::add_metadata(const Metadata& m) {
  if (finished_) throw std::logic_error("recording " + path_ + ": metadata after finish()");
  wait_idle();  // the record's offset is only known once everything before it is written
  MetadataIndex idx;
  idx.offset = position();
  idx.length = write_metadata(pending_, m);
  idx.name = m.name;
  metadata_indexes_.push_back(std::move(idx));
  ++stats_.metadata_count;
}

void McapWriter::close_chunk() {
  if (chunk_.records.empty()) return;
  for (std::size_t k = 0; k < chunk_.used_indexes; ++k) channels_[chunk_.indexes[k].first - 1].slot = 0;
  submit(true);
}

void McapWriter::submit(bool with_chunk) {
  Job job;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!spare_.empty()) {
      job = std::move(spare_.back());
      spare_.pop_back();
    }
  }
  job.prefix.clear();
  job.records.clear();
  job.used_indexes = 0;
  std::swap(job.prefix, pending_);  // pending_ gets the spare's (empty) buffer
  if (with_chunk) std::swap(job, chunk_), std::swap(job.prefix, chunk_.prefix);
  if (chunk_.records.size() == 0 && chunk_.records.data() == nullptr)
    chunk_.records.reserve(options_.chunk_size + 4096);
  if (workers_.empty()) {
    encode(job, *compressors_[0]);
    put(job);
    std::lock_guard<std::mutex> lock(mutex_);
    spare_.push_back(std::move(job));
    return;
  }
  {
    std::unique_lock<std::mutex> lock(mutex_);
    idle_cv_.wait(lock, [this] { return queue_.size() < kQueuedJobs || error_; });
    if (error_) std::rethrow_exception(error_);
    job.seq = next_seq_++;
    queue_.push_back(std::move(job));
  }
  work_cv_.notify_one();
}

void McapWriter::wait_idle() {
  if (workers_.empty()) return;
  std::unique_lock<std::mutex> lock(mutex_);
  idle_cv_.wait(lock, [this] { return (queue_.empty() && busy_ == 0) || error_; });
  if (error_) std::rethrow_exception(error_);
}

void McapWriter::run_worker(std::size_t k) {
  Compressor& compressor = *compressors_[k];
  for (;;) {
    Job job;
    bool failed;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      work_cv_.wait(lock, [this] { return stop_ || !queue_.empty(); });
      if (queue_.empty()) return;
      job = std::move(queue_.front());
      queue_.pop_front();
      ++busy_;
      failed = error_ != nullptr;
    }
    idle_cv_.notify_all();  // a queue slot is free
    std::exception_ptr err;
    if (!failed) {
      try {
        encode(job, compressor);
      } catch (...) {
        err = std::current_exception();
      }
    }
    {
      // Wait for this job's turn: jobs are written in the order they were submitted.
      std::unique_lock<std::mutex> lock(mutex_);
      turn_cv_.wait(lock, [&] { return next_put_ == job.seq; });
      if (err && !error_) error_ = err;
      failed = error_ != nullptr;
    }
    if (!failed) {
      try {
        put(job);  // alone: every other worker waits for its turn above
      } catch (...) {
        err = std::current_exception();
      }
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (err && !error_) error_ = err;
      ++next_put_;
      --busy_;
      spare_.push_back(std::move(job));
    }
    turn_cv_.notify_all();
    idle_cv_.notify_all();
  }
}

void McapWriter::encode(Job& j, Compressor& compressor) const {
  j.encoded.clear();
  if (j.records.empty()) return;
  ChunkIndex& ci = j.index;
  ci.message_start_time = j.start_time;
  ci.message_end_time = j.end_time;
  ci.chunk_start_offset = 0;  // made absolute by put()
  ci.message_index_offsets.clear();
  ci.compression = mcap_name(options_.compression);
  ci.uncompressed_size = j.records.size();

  ByteBuffer& out = j.encoded;
  out.u8(static_cast<std::uint8_t>(Op::Chunk));
  out.u64(0);  // content length, patched below
  out.u64(j.start_time);
  out.u64(j.end_time);
  out.u64(j.records.size());
  out.u32(crc32(j.records.data(), j.records.size()));
  out.str(ci.compression);
  const std::size_t size_at = out.size();
  out.u64(0);  // compressed size, patched below
  ci.compressed_size = compressor.compress(j.records.data(), j.records.size(), out);
  out.patch_u64(size_at, ci.compressed_size);
  ci.chunk_length = out.size();
  out.patch_u64(1, ci.chunk_length - kRecordPrefix);

  for (std::size_t k = 0; k < j.used_indexes; ++k) {
    auto& [id, entries] = j.indexes[k];
    const auto by_time = [](const auto& a, const auto& b) { return a.first < b.first; };
    if (!std::is_sorted(entries.begin(), entries.end(), by_time))
      std::stable_sort(entries.begin(), entries.end(), by_time);
    ci.message_index_offsets[id] = out.size();  // relative until put()
    out.u8(static_cast<std::uint8_t>(Op::MessageIndex));
    out.u64(2 + 4 + 16 * entries.size());
    out.u16(id);
    out.u32(static_cast<std::uint32_t>(16 * entries.size()));
    for (const auto& [t, off] : entries) {
      out.u64(t);
      out.u64(off);
    }
  }
  ci.message_index_length = out.size() - ci.chunk_length;
}

void McapWriter::put(Job& j) {
  if (!j.prefix.empty()) out_.bytes(j.prefix.data(), j.prefix.size());
  flush_out(true);
  if (j.records.empty()) return;
  ChunkIndex ci = j.index;
  ci.chunk_start_offset = file_pos_;
  for (auto& [id, off] : ci.message_index_offsets) off += file_pos_;
  data_crc_.update(j.encoded.data(), j.encoded.size());
  write_all(j.encoded.data(), j.encoded.size());  // straight from the job: no copy
  file_pos_ += j.encoded.size();
  chunk_indexes_.push_back(std::move(ci));
}

void McapWriter::flush() {
  if (finished_) return;
  close_chunk();
  if (!pending_.empty()) submit(false);
  wait_idle();
}

void McapWriter::flush_out(bool data_section) {
  if (out_.empty()) return;
  if (data_section) data_crc_.update(out_.data(), out_.size());
  write_all(out_.data(), out_.size());
  file_pos_ += out_.size();
  out_.clear();
}

void McapWriter::write_all(const std::uint8_t* p, std::size_t n) {
  while (n > 0) {
    const ssize_t w = ::write(fd_, p, n);
    if (w < 0) {
      if (errno == EINTR) continue;
      fail("write failed");
    }
    p += w;
    n -= static_cast<std::size_t>(w);
  }
}

const Statistics& McapWriter::statistics() const {
  stats_.channel_message_counts.clear();
  for (const auto& c : channels_) stats_.channel_message_counts[c.channel.id] = c.count;
  stats_.chunk_count = static_cast<std::uint32_t>(chunk_indexes_.size());
  return stats_;
}

void McapWriter::finish() {
  if (finished_) return;
  finished_ = true;  // even if writing fails below: the file is done either way
  std::exception_ptr failed;
  try {
    close_chunk();
    if (!pending_.empty()) submit(false);
    wait_idle();
  } catch (...) {
    failed = std::current_exception();
  }
  if (!workers_.empty()) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    work_cv_.notify_all();
    for (auto& w : workers_) w.join();
    workers_.clear();
  }
  if (failed) std::rethrow_exception(failed);
  write_data_end(out_, data_crc_.value());
  flush_out(false);

  const std::uint64_t summary_start = file_pos_;
  std::vector<SummaryOffset> groups;
  auto group = [&](Op op, auto&& write_records) {
    const std::uint64_t start = file_pos_ + out_.size();
    write_records();
    const std::uint64_t end = file_pos_ + out_.size();
    if (end > start) groups.push_back({static_cast<std::uint8_t>(op), start, end - start});
  };
  group(Op::Schema, [&] {
    for (const auto& s : schemas_) write_schema(out_, s);
  });
  group(Op::Channel, [&] {
    for (const auto& c : channels_) write_channel(out_, c.channel);
  });
  group(Op::Statistics, [&] { write_statistics(out_, statistics()); });
  group(Op::MetadataIndex, [&] {
    for (const auto& m : metadata_indexes_) write_metadata_index(out_, m);
  });
  group(Op::ChunkIndex, [&] {
    for (const auto& c : chunk_indexes_) write_chunk_index(out_, c);
  });
  const std::uint64_t offsets_start = file_pos_ + out_.size();
  for (const auto& g : groups) write_summary_offset(out_, g);

  Footer f;
  f.summary_start = summary_start;
  f.summary_offset_start = offsets_start;
  const std::size_t footer_at = out_.size();
  write_footer(out_, f);
  // The summary CRC covers everything from summary_start up to the footer's summary_crc field.
  const std::size_t crc_len = footer_at + kRecordPrefix + 16;
  out_.patch_u32(crc_len, crc32(out_.data(), crc_len));
  out_.bytes(kMagic, kMagicSize);
  flush_out(false);
  if (::close(fd_) != 0) {
    fd_ = -1;
    fail("close failed");
  }
  fd_ = -1;
}

}  // namespace cohort::record
