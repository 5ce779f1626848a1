#include "framework/record/replay_source.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "framework/record/run_metadata.h"

namespace cohort::record {

std::vector<std::pair<std::string, std::string>> recorded_channels(const McapReader& reader) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& [id, ch] : reader.channels()) {
    const auto s = reader.schemas().find(ch.schema_id);
    out.emplace_back(ch.topic, s != reader.schemas().end() ? s->second.name : std::string());
  }
  return out;
}

std::uint64_t time_origin(const McapReader& reader) {
  if (reader.find_metadata(kRunMetadataName)) return 0;
  return reader.statistics().message_start_time;
}

ReplaySource::ReplaySource(McapReader& reader, std::uint64_t origin_ns)
    : reader_(reader), origin_ns_(origin_ns) {}

bool ReplaySource::feed(Inlet& inlet) {
  const Channel* ch = reader_.find_channel(inlet.topic);
  if (!ch) return false;
  if (by_channel_.size() <= ch->id) by_channel_.resize(ch->id + 1u, -1);
  by_channel_[ch->id] = static_cast<int>(fed_.size());
  fed_.push_back({inlet.topic, ch->id, inlet.staged, 0});
  return true;
}

void ReplaySource::decode(Fed& f, const std::uint8_t* data, std::size_t size, std::int64_t stamp) {
  if (!f.slot->type->decode_cdr(data, size, f.slot->data)) {
    char when[32];
    std::snprintf(when, sizeof when, "%.6f", static_cast<double>(stamp) * 1e-9);
    throw std::runtime_error("cannot decode the recorded message of " + f.topic + " at t = " + when +
                             " s as " + f.slot->type->name);
  }
  f.slot->stamp_ns = stamp;
  ++f.slot->seq;
  ++f.injected;
}

void ReplaySource::start(std::int64_t start_ns, std::int64_t end_ns) {
  end_ns_ = end_ns;
  pending_ = nullptr;
  cursor_.reset();
  if (fed_.empty() || end_ns < 0) return;
  const std::int64_t from_ns = std::max<std::int64_t>(0, start_ns);
  if (from_ns > 0) prime(from_ns);
  ReadOptions ro;
  for (const Fed& f : fed_) ro.channels.push_back(f.channel);
  ro.start = origin_ns_ + static_cast<std::uint64_t>(from_ns);
  ro.end = origin_ns_ + static_cast<std::uint64_t>(end_ns);
  if (ro.end < ro.start) return;
  cursor_.emplace(reader_.messages(ro));
  pull();
}

bool ReplaySource::rewind(std::int64_t start_ns) {
  for (Fed& f : fed_) f.injected = 0;
  start(start_ns, end_ns_);
  return true;
}

void ReplaySource::prime(std::int64_t start_ns) {
  ReadOptions ro;
  for (const Fed& f : fed_) ro.channels.push_back(f.channel);
  ro.start = origin_ns_;
  ro.end = origin_ns_ + static_cast<std::uint64_t>(start_ns) - 1;
  std::vector<std::vector<std::uint8_t>> bytes(fed_.size());
  std::vector<std::int64_t> stamp(fed_.size(), -1);
  auto cursor = reader_.messages(ro);
  while (const Message* m = cursor.next()) {
    const auto k = static_cast<std::size_t>(by_channel_[m->channel_id]);
    bytes[k].assign(m->data, m->data + m->size);
    stamp[k] = static_cast<std::int64_t>(m->log_time - origin_ns_);
  }
  for (std::size_t k = 0; k < fed_.size(); ++k)
    if (stamp[k] >= 0) decode(fed_[k], bytes[k].data(), bytes[k].size(), stamp[k]);
}

void ReplaySource::pull() {
  pending_ = cursor_ ? cursor_->next() : nullptr;
}

std::optional<std::int64_t> ReplaySource::next_ns() const {
  if (!pending_) return std::nullopt;
  return static_cast<std::int64_t>(pending_->log_time - origin_ns_);
}

void ReplaySource::advance_to(std::int64_t now_ns) {
  while (pending_ && static_cast<std::int64_t>(pending_->log_time - origin_ns_) <= now_ns) {
    const Message& m = *pending_;
    Fed& f = fed_[by_channel_[m.channel_id]];
    const auto stamp = static_cast<std::int64_t>(m.log_time - origin_ns_);
    decode(f, m.data, m.size, stamp);
    pull();
  }
}

}  // namespace cohort::record
