#include "framework/live/topic_counts.h"

#include <algorithm>

namespace cohort::live {

void TopicCounts::reset(std::int64_t from_ns) {
  for (Topic& t : t_) t = Topic();
  // A bucket the count started inside of is not whole.
  first_bucket_ = from_ns <= 0 ? 0 : (from_ns + kBucketNs - 1) / kBucketNs;
}

void TopicCounts::summarize(std::int64_t now_ns, std::vector<Summary>& out) const {
  out.resize(t_.size());
  const std::int64_t now_bucket = bucket_of(now_ns);  // not whole yet
  const std::int64_t lo = std::max(first_bucket_, now_bucket - kWindowBuckets);
  for (std::size_t i = 0; i < t_.size(); ++i) {
    const Topic& t = t_[i];
    Summary& s = out[i];
    s.count = t.count;
    s.last_ns = t.last_ns;
    s.dropped = t.dropped;
    s.window_count = 0;
    s.window_ns = now_bucket > lo ? (now_bucket - lo) * kBucketNs : 0;
    for (std::int64_t b = lo; b < now_bucket; ++b) {
      const std::size_t k = static_cast<std::size_t>(b) & (kRing - 1);
      if (t.id[k] == b) s.window_count += t.n[k];
    }
  }
}

}  // namespace cohort::live
