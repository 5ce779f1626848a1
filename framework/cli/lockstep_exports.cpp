#include "framework/cli/lockstep_exports.h"

namespace cohort {

struct LockstepExports::Export {
  std::size_t producer = 0;
  std::uint64_t period = 1;  // ticks
  TopicReads reads;
  std::unique_ptr<Slot> held;  // a copy of the last sample published, when not sent
  bool holding = false;
  std::uint64_t held_tick = 0;
  std::uint64_t evaluated_steps = 0;  // producer steps when the held sample was last looked at
  std::int64_t last_sent_tick = -1;
  std::uint64_t reported_steps = 0;
  std::uint64_t sent = 0;
};

LockstepExports::LockstepExports(Executor& ex, const lockstep::Plan& plan, std::vector<TopicReads> reads,
                                 Send send, Report report)
    : ex_(ex), send_(std::move(send)), report_(std::move(report)) {
  for (std::size_t i = 0; i < plan.exports.size(); ++i) {
    auto e = std::make_unique<Export>();
    e->producer = static_cast<std::size_t>(ex.find(plan.exports[i].producer));
    e->period = plan.exports[i].period_ticks;
    e->reads = std::move(reads.at(i));
    e->held = plan.exports[i].type->make_slot(plan.exports[i].type);
    exports_.push_back(std::move(e));
  }
}

LockstepExports::~LockstepExports() = default;

void LockstepExports::published(std::size_t i, const Slot& sample) {
  Export& e = *exports_[i];
  if (e.holding) ++dropped_;  // superseded before anyone read it
  e.holding = false;
  const auto tick = static_cast<std::uint64_t>(sample.stamp_ns / ex_.step_ns());
  if (e.reads.needed(tick, tick + e.period)) {
    send_(i, sample);
    ++e.sent;
    e.last_sent_tick = static_cast<std::int64_t>(tick);
    return;
  }
  sample.type->copy(sample.data, e.held->data);
  e.held->stamp_ns = sample.stamp_ns;
  e.holding = true;
  e.held_tick = tick;
  e.evaluated_steps = ex_.stats(e.producer).steps;
}

void LockstepExports::release() {
  for (std::size_t i = 0; i < exports_.size(); ++i) {
    Export& e = *exports_[i];
    if (!e.holding) continue;
    const std::uint64_t steps = ex_.stats(e.producer).steps;
    if (steps == e.evaluated_steps) continue;
    // The producer stepped on without a newer sample: a read before its next step sees this one.
    const std::uint64_t last = (steps - 1) * e.period;
    e.evaluated_steps = steps;
    if (!e.reads.needed(e.held_tick, last + e.period)) continue;
    send_(i, *e.held);
    ++e.sent;
    e.last_sent_tick = static_cast<std::int64_t>(e.held_tick);
    e.holding = false;
  }
}

bool LockstepExports::report_needed() const {
  for (const auto& e : exports_) {
    const std::uint64_t steps = ex_.stats(e->producer).steps;
    if (steps <= e->reported_steps) continue;
    const std::uint64_t last = (steps - 1) * e->period;
    if (static_cast<std::int64_t>(last) > e->last_sent_tick && e->reads.needed(last, last + e->period))
      return true;
  }
  return false;
}

void LockstepExports::report() {
  report_();
  for (auto& e : exports_) e->reported_steps = ex_.stats(e->producer).steps;
}

void LockstepExports::before_wait() {
  release();
  if (report_needed()) report();
}

void LockstepExports::advance_to(std::int64_t) {
  release();
  if (report_needed()) report();
}

std::vector<std::uint64_t> LockstepExports::sent() const {
  std::vector<std::uint64_t> n;
  for (const auto& e : exports_) n.push_back(e->sent);
  return n;
}

}  // namespace cohort
