#include "framework/record/recorder.h"

#include <sys/stat.h>

namespace cohort::record {
namespace {
constexpr std::uint8_t kCdr = 1;     // payload: CDR bytes
constexpr std::uint8_t kStruct = 2;  // payload: the message struct, encoded by the writer thread
constexpr std::size_t kBlocks = 256;
}  // namespace

Recorder::Recorder(const std::string& path, RecorderOptions options)
    : options_(std::move(options)),
      writer_(std::make_unique<McapWriter>(path, options_.writer)),
      ring_(options_.queue_bytes),
      blocks_(new std::atomic<Slot*>[kBlocks]) {
  for (std::size_t i = 0; i < kBlocks; ++i) blocks_[i].store(nullptr, std::memory_order_relaxed);
  for (const auto& m : options_.metadata) writer_->add_metadata(m);
  summary_.path = path;
  thread_ = std::thread([this] { run(); });
}

Recorder::~Recorder() {
  finish();
}

Recorder::Slot* Recorder::slot(std::uint16_t id) const {
  if (id == 0 || id > channel_count_.load(std::memory_order_acquire)) return nullptr;
  Slot* block = blocks_[id / kBlock].load(std::memory_order_acquire);
  return block == nullptr ? nullptr : &block[id % kBlock];
}

std::uint64_t Recorder::dropped(std::uint16_t id) const {
  const Slot* s = slot(id);
  return s ? s->dropped.load(std::memory_order_relaxed) : 0;
}

std::uint16_t Recorder::add_channel(const std::string& topic, const MsgType* type) {
  if (type == nullptr) throw std::invalid_argument("recorder: channel " + topic + " has no message type");
  if (options_.encode_in == EncodeIn::Writer && type->size > ring_.max_payload())
    throw std::invalid_argument("recorder: " + type->name + " (" + std::to_string(type->size) +
                                " bytes) is too large for a queue of " + std::to_string(ring_.capacity()) +
                                " bytes; raise RecorderOptions::queue_bytes");
  std::lock_guard<std::mutex> lock(channels_mutex_);
  const std::uint32_t id = channel_count_.load(std::memory_order_relaxed) + 1;
  if (id > 0xFFFF) throw std::invalid_argument("recorder: too many channels (at most 65535)");
  if (blocks_[id / kBlock].load(std::memory_order_relaxed) == nullptr) {
    owned_blocks_.emplace_back(new Slot[kBlock]);
    blocks_[id / kBlock].store(owned_blocks_.back().get(), std::memory_order_release);
  }
  Slot& s = blocks_[id / kBlock].load(std::memory_order_relaxed)[id % kBlock];
  s.topic = topic;
  s.type = type;
  // The slot is published before the writer thread is told of it: that thread's apply_commands()
  // looks the slot up by id, and an id past channel_count_ is no slot.
  channel_count_.store(id, std::memory_order_release);  // publishes the slot to push() and slot()
  {
    std::lock_guard<std::mutex> c(commands_mutex_);
    new_channels_.push_back(static_cast<std::uint16_t>(id));
  }
  return static_cast<std::uint16_t>(id);
}

void Recorder::add_metadata(const Metadata& m) {
  std::lock_guard<std::mutex> c(commands_mutex_);
  new_metadata_.push_back(m);
}

bool Recorder::push(std::uint16_t id, std::int64_t log_time_ns, const void* msg) {
  return enqueue(id, log_time_ns, msg, true);
}

bool Recorder::try_push(std::uint16_t id, std::int64_t log_time_ns, const void* msg) {
  return enqueue(id, log_time_ns, msg, false);
}

bool Recorder::enqueue(std::uint16_t id, std::int64_t log_time_ns, const void* msg, bool count_full) {
  Slot* s = slot(id);
  if (s == nullptr || msg == nullptr) return false;
  if (log_time_ns < 0) log_time_ns = 0;
  bool ok;
  if (options_.encode_in == EncodeIn::Writer) {
    ok = ring_.try_put(kStruct, id, log_time_ns, msg, s->type->size);
  } else {
    thread_local std::vector<std::uint8_t> bytes;
    bytes.clear();
    s->type->encode_cdr(msg, bytes);
    ok = ring_.try_put(kCdr, id, log_time_ns, bytes.data(), bytes.size());
  }
  if (!ok && (count_full || ring_.closed())) s->dropped.fetch_add(1, std::memory_order_relaxed);
  return ok;
}

void Recorder::apply_commands() {
  std::vector<std::uint16_t> channels;
  std::vector<Metadata> metadata;
  {
    std::lock_guard<std::mutex> c(commands_mutex_);
    channels.swap(new_channels_);
    metadata.swap(new_metadata_);
  }
  for (std::uint16_t id : channels) {
    Slot* s = slot(id);
    try {
      if (error_.empty()) s->writer_id = writer_->add_channel(s->topic, s->type);
    } catch (const std::exception& e) {
      error_ = e.what();
    }
  }
  for (const auto& m : metadata) {
    try {
      if (error_.empty()) writer_->add_metadata(m);
    } catch (const std::exception& e) {
      error_ = e.what();
    }
  }
}

void Recorder::handle(const RingEntry& e, const std::uint8_t* payload) {
  Slot* s = slot(e.channel);
  if (s->writer_id == 0 && error_.empty()) apply_commands();  // pushed right after add_channel
  if (!error_.empty() || s->writer_id == 0) {
    s->dropped.fetch_add(1, std::memory_order_relaxed);
    return;
  }
  const std::uint8_t* data = payload;
  std::size_t n = e.size;
  if (e.kind == kStruct) {
    scratch_.clear();
    s->type->encode_cdr(payload, scratch_);
    data = scratch_.data();
    n = scratch_.size();
  }
  const auto t = static_cast<std::uint64_t>(e.time);
  try {
    writer_->write(s->writer_id, t, t, data, n);
    ++s->written;
  } catch (const std::exception& ex) {
    error_ = ex.what();
    s->dropped.fetch_add(1, std::memory_order_relaxed);
  }
}

void Recorder::run() {
  const auto max_age = std::chrono::duration<double>(options_.max_chunk_age_s);
  for (;;) {
    const bool stopping = stop_.load(std::memory_order_acquire);
    apply_commands();
    const std::size_t n = ring_.drain([this](const RingEntry& e, const std::uint8_t* p) { handle(e, p); });
    if (error_.empty() && options_.max_chunk_age_s > 0) {
      const auto now = std::chrono::steady_clock::now();
      if (writer_->open_chunk_bytes() == 0) {
        chunk_open_ = false;
      } else if (!chunk_open_) {
        chunk_open_ = true;
        chunk_opened_ = now;
      } else if (now - chunk_opened_ >= max_age) {
        try {
          writer_->flush();  // bounds what a crash can lose
        } catch (const std::exception& e) {
          error_ = e.what();
        }
        chunk_open_ = false;
      }
    }
    if (n == 0) {
      if (stopping) break;  // stop_ was set before this drain, so the ring is empty for good
      std::this_thread::sleep_for(std::chrono::microseconds(500));
    }
  }
  apply_commands();
  try {
    writer_->finish();
  } catch (const std::exception& e) {
    if (error_.empty()) error_ = e.what();
  }
}

RecordSummary Recorder::finish() {
  if (finished_) return summary_;
  finished_ = true;
  ring_.close();  // no entry can be added after this, so the drain below sees every one
  stop_.store(true, std::memory_order_release);
  if (thread_.joinable()) thread_.join();
  summary_.error = error_;
  const std::uint32_t count = channel_count_.load(std::memory_order_acquire);
  for (std::uint32_t id = 1; id <= count; ++id) {
    const Slot* s = slot(static_cast<std::uint16_t>(id));
    summary_.channels.push_back(
        {static_cast<std::uint16_t>(id), s->topic, s->written, s->dropped.load(std::memory_order_relaxed)});
    summary_.written += s->written;
    summary_.dropped += summary_.channels.back().dropped;
  }
  struct stat st {};
  if (::stat(summary_.path.c_str(), &st) == 0) summary_.bytes = static_cast<std::uint64_t>(st.st_size);
  return summary_;
}

}  // namespace cohort::record
