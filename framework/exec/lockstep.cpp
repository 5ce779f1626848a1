#include "framework/exec/lockstep.h"

#include <algorithm>
#include <chrono>
#include <stdexcept>

namespace cohort::lockstep {

namespace {

void add_unique(std::vector<std::string>& list, const std::string& s) {
  if (std::find(list.begin(), list.end(), s) == list.end()) list.push_back(s);
}

}  // namespace

Plan make_plan(const GraphSpec& whole, const std::string& process, const Registry& registry) {
  Plan plan;
  plan.process = process;
  std::map<std::string, std::size_t> exported;  // per producing process: topics seen so far
  for (const CrossTopic& t : cross_topics(whole, registry)) {
    const std::size_t rank = exported[t.process]++;
    if (t.process == process) {
      plan.exports.push_back(t);
      for (const std::string& p : t.consumers) add_unique(plan.receivers, p);
    }
    if (std::find(t.consumers.begin(), t.consumers.end(), process) != t.consumers.end()) {
      plan.imports.push_back(t);
      plan.import_rank.push_back(rank);
      add_unique(plan.senders, t.process);
    }
  }
  return plan;
}

Outbox::Outbox(Executor& ex, const Plan& plan, Send send) : ex_(ex), send_(std::move(send)) {
  for (std::size_t i = 0; i < plan.exports.size(); ++i) {
    const int topic = ex.find_topic(plan.exports[i].topic);
    if (topic < 0)
      throw std::invalid_argument("lockstep: this process does not produce " + plan.exports[i].topic);
    producer_.push_back(ex.topics()[topic].component);
    export_of_topic_[topic] = i;
    ex.subscribe(topic, *this);
  }
  samples_.assign(plan.exports.size(), 0);
}

void Outbox::on_sample(const Topic& topic, const Slot& sample) {
  const std::size_t i = export_of_topic_.at(topic.index);
  ++samples_[i];
  send_(i, sample);
}

Report Outbox::report() const {
  Report r;
  r.samples = samples_;
  for (int p : producer_) r.steps.push_back(ex_.stats(static_cast<std::size_t>(p)).steps);
  return r;
}

Inbox::Inbox(Executor& ex, const Plan& plan, BeforeWait before_wait, const std::atomic<bool>* stop)
    : step_ns_(ex.step_ns()), before_wait_(std::move(before_wait)), stop_(stop) {
  channels_.resize(plan.imports.size());
  for (std::size_t i = 0; i < plan.imports.size(); ++i) {
    Channel& c = channels_[i];
    c.topic = plan.imports[i];
    c.rank = plan.import_rank[i];
    c.inlet = ex.inlet(c.topic.topic);
    if (!c.inlet)
      throw std::invalid_argument("lockstep: this process has no external channel " + c.topic.topic);
    c.inlet->on_demand = this;
    by_inlet_[c.inlet] = i;
  }
}

void Inbox::deliver(std::size_t topic, std::int64_t stamp_ns, const void* msg) {
  Channel& c = channels_.at(topic);
  auto slot = c.topic.type->make_slot(c.topic.type);
  c.topic.type->copy(msg, slot->data);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    c.queue.emplace_back(stamp_ns, std::move(slot));
    c.newest_ns = std::max(c.newest_ns, stamp_ns);
    ++c.received;
  }
  changed_.notify_all();
}

void Inbox::report(const std::string& from, const Report& r) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    Report& kept = reports_[from];
    // Reports only grow; one that arrives late is older than the one kept.
    const bool newer =
        kept.steps.empty() ||
        std::lexicographical_compare(kept.samples.begin(), kept.samples.end(), r.samples.begin(),
                                     r.samples.end()) ||
        std::lexicographical_compare(kept.steps.begin(), kept.steps.end(), r.steps.begin(), r.steps.end());
    if (newer) kept = r;
  }
  changed_.notify_all();
}

void Inbox::fail(const std::string& why) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (failure_.empty()) failure_ = why;
  }
  changed_.notify_all();
}

std::vector<std::uint64_t> Inbox::delivered() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<std::uint64_t> n;
  for (const Channel& c : channels_) n.push_back(c.received);
  return n;
}

// Under mutex_: are the producer's first `steps` steps and all their samples here?
bool Inbox::complete(const Channel& c, std::uint64_t steps) const {
  const auto last_tick = static_cast<std::int64_t>((steps - 1) * c.topic.period_ticks);
  if (c.newest_ns >= last_tick * step_ns_) return true;
  const auto r = reports_.find(c.topic.process);
  if (r == reports_.end() || c.rank >= r->second.steps.size()) return false;
  return r->second.steps[c.rank] >= steps && c.received >= r->second.samples[c.rank];
}

// Under mutex_: stages the latest sample stamped at or before upto_ns, dropping older ones.
void Inbox::stage(Channel& c, std::int64_t upto_ns) {
  std::unique_ptr<Slot> latest;
  std::int64_t stamp = 0;
  while (!c.queue.empty() && c.queue.front().first <= upto_ns) {
    stamp = c.queue.front().first;
    latest = std::move(c.queue.front().second);
    c.queue.pop_front();
  }
  if (!latest) return;
  c.topic.type->copy(latest->data, c.inlet->staged->data);
  c.inlet->staged->stamp_ns = stamp;
  ++c.inlet->staged->seq;
}

void Inbox::wait_until_complete(Channel& c, std::uint64_t steps) {
  std::unique_lock<std::mutex> lock(mutex_);
  bool told = false;
  while (!complete(c, steps)) {
    if (!failure_.empty()) throw std::runtime_error(failure_);
    if (stop_ && stop_->load(std::memory_order_relaxed)) throw RunStopped();
    if (!told) {  // peers may be waiting on this process: tell them where it stands first
      lock.unlock();
      if (before_wait_) before_wait_();
      told = true;
      lock.lock();
      continue;
    }
    changed_.wait_for(lock, std::chrono::milliseconds(50));
  }
  const auto last_tick = static_cast<std::int64_t>((steps - 1) * c.topic.period_ticks);
  stage(c, last_tick * step_ns_);
  c.settled_steps = steps;
}

void Inbox::settle(Inlet& inlet, std::int64_t now_ns, bool this_tick) {
  const auto it = by_inlet_.find(&inlet);
  if (it == by_inlet_.end()) return;
  Channel& c = channels_[it->second];
  const auto k = static_cast<std::uint64_t>(now_ns / step_ns_);
  const std::uint64_t p = c.topic.period_ticks;
  // The producer steps at ticks 0, p, 2p, ...: how many of those steps come before this read.
  const std::uint64_t steps = this_tick ? k / p + 1 : (k == 0 ? 0 : (k - 1) / p + 1);
  if (steps <= c.settled_steps) return;
  wait_until_complete(c, steps);
}

}  // namespace cohort::lockstep
