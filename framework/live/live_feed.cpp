#include "framework/live/live_feed.h"

namespace cohort::live {

LiveFeed::LiveFeed(std::size_t max_batch_bytes) : max_batch_bytes_(max_batch_bytes) {}

void LiveFeed::on_subscribe(const Topic& topic) {
  const auto k = static_cast<std::size_t>(topic.index);
  if (topics_.size() <= k) topics_.resize(k + 1);
  while (wanted_.size() <= k) wanted_.emplace_back(0);
  std::lock_guard<std::mutex> lock(mutex_);
  if (overflow_.size() <= k) overflow_.resize(k + 1);
  topics_[k] = FeedTopic{topic.name, topic.type, topic.component};
}

void LiveFeed::want(int topic, int delta) {
  wanted_[static_cast<std::size_t>(topic)].fetch_add(delta, std::memory_order_relaxed);
}

void LiveFeed::on_sample(const Topic& topic, const Slot& sample) {
  const auto k = static_cast<std::size_t>(topic.index);
  if (wanted_[k].load(std::memory_order_relaxed) <= 0) return;
  std::lock_guard<std::mutex> lock(mutex_);
  if (batch_.bytes.size() < max_batch_bytes_) {
    const std::size_t offset = batch_.bytes.size();
    topic.type->encode_cdr(sample.data, batch_.bytes);
    batch_.samples.push_back({topic.index, sample.stamp_ns, offset, batch_.bytes.size() - offset});
    return;
  }
  Overflow& o = overflow_[k];
  if (o.held) {
    dropped_.fetch_add(1, std::memory_order_relaxed);
  } else {
    overflow_held_.push_back(topic.index);
  }
  o.held = true;
  o.stamp_ns = sample.stamp_ns;
  o.bytes.clear();
  topic.type->encode_cdr(sample.data, o.bytes);
}

void LiveFeed::take(FeedBatch& out) {
  out.clear();
  std::lock_guard<std::mutex> lock(mutex_);
  std::swap(out, batch_);
  for (int k : overflow_held_) {
    Overflow& o = overflow_[static_cast<std::size_t>(k)];
    const std::size_t offset = out.bytes.size();
    out.bytes.insert(out.bytes.end(), o.bytes.begin(), o.bytes.end());
    out.samples.push_back({k, o.stamp_ns, offset, o.bytes.size()});
    o.held = false;
  }
  overflow_held_.clear();
}

}  // namespace cohort::live
