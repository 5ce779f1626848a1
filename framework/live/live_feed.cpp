#include "framework/live/live_feed.h"

namespace cohort::live {

LiveFeed::LiveFeed(std::size_t max_batch_bytes) : max_batch_bytes_(max_batch_bytes) {}

std::size_t LiveFeed::slot_of(std::size_t k) {
  if (topics_.size() <= k) topics_.resize(k + 1);
  while (wanted_.size() <= k) wanted_.emplace_back(0);
  if (latest_.size() <= k) latest_.resize(k + 1);
  counts_.resize(topics_.size());
  std::lock_guard<std::mutex> lock(mutex_);
  if (overflow_.size() <= k) overflow_.resize(k + 1);
  return k;
}

void LiveFeed::on_subscribe(const Topic& topic) {
  FeedTopic& t = topics_[slot_of(static_cast<std::size_t>(topic.index))];
  t.name = topic.name;
  t.schema_name = topic.type->name;
  t.schema = topic.type->idl ? topic.type->idl() : std::string();
  t.type = topic.type;
  t.slot = topic.slot;
}

int LiveFeed::add_channel(FeedTopic topic) {
  const std::size_t k = slot_of(topics_.size());
  topics_[k] = std::move(topic);
  return static_cast<int>(k);
}

void LiveFeed::set_start(std::int64_t start_ns) {
  start_ns_ = start_ns;
  counts_.reset(start_ns);
}

void LiveFeed::want(int topic, int delta) {
  wanted_[static_cast<std::size_t>(topic)].fetch_add(delta, std::memory_order_relaxed);
}

template <class Fill>
void LiveFeed::hand_off(std::size_t k, std::int64_t stamp_ns, Fill&& fill) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (batch_.bytes.size() < max_batch_bytes_) {
    const std::size_t offset = batch_.bytes.size();
    fill(batch_.bytes);
    batch_.samples.push_back({static_cast<int>(k), stamp_ns, offset, batch_.bytes.size() - offset});
    return;
  }
  Held& o = overflow_[k];
  if (o.held) {
    dropped_.fetch_add(1, std::memory_order_relaxed);
    counts_.drop(k);
  } else {
    overflow_held_.push_back(static_cast<int>(k));
  }
  o.held = true;
  o.stamp_ns = stamp_ns;
  o.bytes.clear();
  fill(o.bytes);
}

void LiveFeed::on_sample(const Topic& topic, const Slot& sample) {
  const auto k = static_cast<std::size_t>(topic.index);
  counts_.count(k, sample.stamp_ns);
  if (seeking_ || !wanted(k)) return;  // during a seek the slot keeps the latest
  hand_off(k, sample.stamp_ns,
           [&](std::vector<std::uint8_t>& out) { topic.type->encode_cdr(sample.data, out); });
}

void LiveFeed::push(int topic, std::int64_t stamp_ns, const std::uint8_t* data, std::size_t size) {
  const auto k = static_cast<std::size_t>(topic);
  counts_.count(k, stamp_ns);
  Held& h = latest_[k];
  h.held = true;
  h.stamp_ns = stamp_ns;
  h.bytes.assign(data, data + size);
  if (seeking_ || !wanted(k)) return;
  hand_off(k, stamp_ns, [&](std::vector<std::uint8_t>& out) { out.insert(out.end(), data, data + size); });
}

void LiveFeed::end_seek() {
  seeking_ = false;
  for (std::size_t k = 0; k < topics_.size(); ++k) {
    const Held& h = latest_[k];
    const FeedTopic& t = topics_[k];
    if (!wanted(k)) continue;
    if (h.held)
      hand_off(k, h.stamp_ns, [&](std::vector<std::uint8_t>& out) {
        out.insert(out.end(), h.bytes.begin(), h.bytes.end());
      });
    else if (t.slot && t.slot->seq > 0)
      hand_off(k, t.slot->stamp_ns,
               [&](std::vector<std::uint8_t>& out) { t.type->encode_cdr(t.slot->data, out); });
  }
}

void LiveFeed::on_rewind() {
  counts_.reset(start_ns_);
  for (Held& h : latest_) h.held = false;
}

void LiveFeed::take(FeedBatch& out) {
  out.clear();
  std::lock_guard<std::mutex> lock(mutex_);
  std::swap(out, batch_);
  for (int k : overflow_held_) {
    Held& o = overflow_[static_cast<std::size_t>(k)];
    const std::size_t offset = out.bytes.size();
    out.bytes.insert(out.bytes.end(), o.bytes.begin(), o.bytes.end());
    out.samples.push_back({k, o.stamp_ns, offset, o.bytes.size()});
    o.held = false;
  }
  overflow_held_.clear();
}

}  // namespace cohort::live
