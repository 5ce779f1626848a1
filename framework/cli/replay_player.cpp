#include "framework/cli/replay_player.h"

#include <algorithm>

#include "framework/exec/pacer.h"

namespace cohort {

ReplayPlayer::ReplayPlayer(record::McapReader& reader, record::ReadOptions window, std::uint64_t origin_ns)
    : reader_(reader), window_(std::move(window)), origin_ns_(origin_ns) {}

std::int64_t ReplayPlayer::next_ns() const {
  return next_ ? time_of(*next_) : std::max<std::int64_t>(released_ns_, 0);
}

void ReplayPlayer::restart() {
  cursor_.emplace(reader_.messages(window_));
  next_ = cursor_->next();
  released_ns_ = -1;
}

void ReplayPlayer::release(const PlayOptions& o, PlayResult& r) {
  const record::Message& m = *next_;
  PlayedChannel& c = r.channels[m.channel_id];
  if (c.count == 0) c.first_ns = m.log_time;
  c.last_ns = m.log_time;
  ++c.count;
  released_ns_ = time_of(m);
  if (o.on_message) o.on_message(m, released_ns_);
  next_ = cursor_->next();
}

void ReplayPlayer::seek_to(std::int64_t t_ns, const PlayOptions& o, PlayResult& r) {
  if (released_ns_ >= 0 && t_ns < released_ns_) {
    restart();
    if (o.on_rewind) o.on_rewind();
  }
  while (next_ && time_of(*next_) <= t_ns) {
    if (o.stop && o.stop->load(std::memory_order_relaxed)) return;
    release(o, r);
  }
}

PlayResult ReplayPlayer::run(const PlayOptions& o) {
  PlayResult r;
  double rate = o.rate;
  restart();
  const Pacer whole(1.0);
  Pacer pacer(rate > 0 ? rate : 1.0);
  double offset_s = 0;    // recorded time of the loops before this one [s]
  double pass_s = 0;      // recorded time of the last message released in this loop [s]
  double paced_from = 0;  // recorded time at which the pacer started [s]
  auto played_s = [&](const record::Message& m) {
    return offset_s + double(m.log_time - window_.start) * 1e-9;
  };
  while (!(o.stop && o.stop->load(std::memory_order_relaxed))) {
    if (o.gate && consult_gate(o.gate, rate, false, o.stop, [&](std::int64_t t) { seek_to(t, o, r); })) {
      pacer = Pacer(rate > 0 ? rate : 1.0);
      paced_from = next_ ? played_s(*next_) : 0;
    }
    if (o.stop && o.stop->load(std::memory_order_relaxed)) break;
    if (!next_) {
      if (!o.loop || released_ns_ < 0) break;
      offset_s += pass_s;
      restart();
      if (o.on_rewind) o.on_rewind();
      continue;
    }
    if (rate > 0) r.worst_late_s = std::max(r.worst_late_s, pacer.wait(played_s(*next_) - paced_from));
    pass_s = played_s(*next_) - offset_s;
    release(o, r);
  }
  r.wall_s = whole.elapsed_s();
  return r;
}

}  // namespace cohort
