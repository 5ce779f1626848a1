#include "framework/record/run_recording.h"

#include <fnmatch.h>

namespace cohort::record {

TopicFilter::TopicFilter(const std::string& patterns) {
  std::size_t start = 0;
  while (start <= patterns.size()) {
    std::size_t end = patterns.find(',', start);
    if (end == std::string::npos) end = patterns.size();
    std::string p = patterns.substr(start, end - start);
    const auto first = p.find_first_not_of(" \t");
    const auto last = p.find_last_not_of(" \t");
    if (first != std::string::npos) patterns_.push_back(p.substr(first, last - first + 1));
    start = end + 1;
  }
}

bool TopicFilter::matches(const std::string& topic) const {
  if (patterns_.empty()) return true;
  for (const auto& p : patterns_)
    if (::fnmatch(p.c_str(), topic.c_str(), 0) == 0) return true;
  return false;
}

RunRecording::RunRecording(const std::string& path, const Metadata& run, bool wall_clock) : path_(path) {
  RecorderOptions o;
  o.metadata.push_back(run);
  // A simulated run stays byte-identical (chunks are bounded by log time only); on a wall clock
  // a quiet period must not leave data unwritten for long.
  if (wall_clock) o.max_chunk_age_s = 1.0;
  recorder_ = std::make_unique<Recorder>(path, o);
}

void RunRecording::on_subscribe(const Topic& topic) {
  const auto k = static_cast<std::size_t>(topic.index);
  if (channel_.size() <= k) channel_.resize(k + 1, 0);
  channel_[k] = recorder_->add_channel(topic.name, topic.type);
}

void RunRecording::add_dropped(std::vector<std::uint64_t>& by_topic) const {
  for (std::size_t k = 0; k < channel_.size() && k < by_topic.size(); ++k)
    if (channel_[k] != 0) by_topic[k] += recorder_->dropped(channel_[k]);
}

bool RunRecording::finish(std::FILE* err, bool quiet) {
  if (!finished_) {
    finished_ = true;
    summary_ = recorder_->finish();
  }
  const RecordSummary& s = summary_;
  if (!s.ok()) {
    std::fprintf(err, "cohort: error: %s\n", s.error.c_str());
    return false;
  }
  if (!quiet)
    std::fprintf(err, "recorded %llu messages on %zu channels to %s (%.1f MB)\n",
                 static_cast<unsigned long long>(s.written), s.channels.size(), path_.c_str(),
                 static_cast<double>(s.bytes) / 1e6);
  if (s.dropped > 0) {
    std::fprintf(err, "warning: recording %s dropped %llu messages (the queue was full):", path_.c_str(),
                 static_cast<unsigned long long>(s.dropped));
    for (const auto& c : s.channels)
      if (c.dropped > 0)
        std::fprintf(err, " %s %llu", c.topic.c_str(), static_cast<unsigned long long>(c.dropped));
    std::fprintf(err, "\n");
  }
  return true;
}

}  // namespace cohort::record
