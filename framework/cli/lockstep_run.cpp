#include "framework/cli/lockstep_run.h"

#include <chrono>
#include <cstdio>

#include "framework/cli/processes.h"
#include "framework/dds/lockstep_link.h"
#include "framework/dds/participant.h"

namespace cohort {
namespace {

dds::LinkTopic link_topic(const CrossTopic& t) {
  return dds::LinkTopic{t.topic, t.type, t.process, t.consumers};
}

dds::LinkPlan link_plan(const lockstep::Plan& plan, std::uint64_t run) {
  dds::LinkPlan p;
  p.process = plan.process;
  for (const CrossTopic& t : plan.exports) p.exports.push_back(link_topic(t));
  for (const CrossTopic& t : plan.imports) p.imports.push_back(link_topic(t));
  p.run = run;
  return p;
}

}  // namespace

/// When this process reports. The lockstep rule reports only before a wait. A producer whose step
/// publishes nothing on an export (plant.obstacles, published once a second) then leaves that
/// topic's consumers waiting until this process itself waits, idle while it computes. So before
/// each tick, when the producer of an export has stepped past its last sample since the last
/// report, this process reports at once; and before a wait it reports only then too, since a
/// sample stamped at its producer's last step tells the consumers as much (robots, whose cameras
/// and controllers publish on every step, then never report). A source that provides nothing:
/// Source::advance_to is the executor's call before each tick.
class LockstepRun::Reporter final : public Source {
 public:
  Reporter(LockstepRun& run, Executor& ex, const lockstep::Plan& plan) : run_(run), ex_(ex) {
    for (const CrossTopic& t : plan.exports)
      exports_.push_back({static_cast<std::size_t>(ex.find(t.producer)),
                          static_cast<std::int64_t>(t.period_ticks) * ex.step_ns()});
  }
  /// A sample of export i stamped stamp_ns [ns] was sent.
  void sent(std::size_t i, std::int64_t stamp_ns) { exports_[i].last_stamp_ns = stamp_ns; }
  /// A report was sent: it covers every step done so far.
  void reported() {
    for (Export& e : exports_) e.reported_steps = ex_.stats(e.producer).steps;
  }
  /// Would a report tell a consumer anything its samples do not: has an export's producer
  /// stepped past its last sample since the last report?
  bool needed() const {
    for (const Export& e : exports_) {
      const std::uint64_t steps = ex_.stats(e.producer).steps;
      if (steps > e.reported_steps && static_cast<std::int64_t>(steps - 1) * e.period_ns > e.last_stamp_ns)
        return true;
    }
    return false;
  }
  void advance_to(std::int64_t) override {
    if (needed()) run_.tell_peers();
  }

 private:
  struct Export {
    std::size_t producer;
    std::int64_t period_ns;
    std::int64_t last_stamp_ns = -1;
    std::uint64_t reported_steps = 0;
  };
  LockstepRun& run_;
  Executor& ex_;
  std::vector<Export> exports_;
};

LockstepRun::LockstepRun(const DdsRunArgs& dds_args, const GraphSpec& whole, const std::string& process,
                         const Registry& registry, Executor& ex, const StopOnSignal& signals)
    : signals_(signals), ex_(ex) {
  const GraphSpec tagged = with_main_process(whole);
  plan_ = lockstep::make_plan(tagged, process, registry);
  dds::DdsOptions o;
  o.domain = dds_args.domain;
  o.network = dds_args.network;
  // finish() waits for the peers' acknowledgements itself; lingering in the writers' deletion
  // would only hold a failed process up for a second per writer that a lost peer never acked.
  o.writer_linger_s = 0;
  participant_ = std::make_unique<dds::DdsParticipant>(o);
  outbox_ =
      std::make_unique<lockstep::Outbox>(ex, plan_, [this](std::size_t i, const Slot& s) { send(i, s); });
  inbox_ = std::make_unique<lockstep::Inbox>(
      ex, plan_,
      [this] {  // the rule's report before a wait, when it says more than the samples sent
        ++waits_;
        if (reporter_->needed()) tell_peers();
      },
      signals.flag());
  dds::LinkHandlers h;
  h.sample = [this](std::size_t i, std::int64_t stamp_ns, const void* msg) {
    inbox_->deliver(i, stamp_ns, msg);
  };
  h.progress = [this](const std::string& peer, const std::vector<std::uint64_t>& steps,
                      const std::vector<std::uint64_t>& samples) {
    inbox_->report(peer, lockstep::Report{steps, samples});
  };
  h.fail = [this](const std::string& why) { inbox_->fail(why); };
  h.stopped = [this](const std::string&) { signals_.request(); };
  link_ = std::make_unique<dds::LockstepLink>(*participant_, link_plan(plan_, run_hash(whole)), std::move(h));
  reporter_ = std::make_unique<Reporter>(*this, ex, plan_);
  ex.add_source(*reporter_);
}

LockstepRun::~LockstepRun() = default;

void LockstepRun::send(std::size_t i, const Slot& sample) {
  link_->send(i, sample);
  reporter_->sent(i, sample.stamp_ns);
}

void LockstepRun::tell_peers() {
  const lockstep::Report r = outbox_->report();
  link_->report(r.steps, r.samples);
  reporter_->reported();
  ++reports_;
}

bool LockstepRun::start(double timeout_s) {
  const auto timeout = std::chrono::milliseconds(static_cast<long long>(timeout_s * 1e3));
  return link_->start(timeout, signals_.flag());
}

void LockstepRun::finish(dds::RunState end) {
  const lockstep::Report r = outbox_->report();
  // A failed or stopped run tells the peers that still listen; a lost one never acknowledges.
  const auto timeout = std::chrono::milliseconds(end == dds::RunState::Finished ? 5000 : 200);
  if (!link_->finish(end, r.steps, r.samples, timeout) && end == dds::RunState::Finished)
    std::fprintf(stderr, "warning: lockstep: not every peer acknowledged the end of the run\n");
}

void LockstepRun::report(bool quiet, double sim_s) const {
  const dds::LockstepLink::Stats s = link_->stats();
  if (s.foreign > 0)
    std::fprintf(stderr, "warning: lockstep: %llu samples from writers outside the run were dropped\n",
                 static_cast<unsigned long long>(s.foreign));
  if (quiet) return;
  std::fprintf(
      stderr,
      "lockstep: %s: %llu samples sent on %zu topics, %llu received on %zu; waited on its peers %llu "
      "times (%.1f per simulated second); %llu reports sent\n",
      plan_.process.c_str(), static_cast<unsigned long long>(s.sent), plan_.exports.size(),
      static_cast<unsigned long long>(s.received), plan_.imports.size(),
      static_cast<unsigned long long>(waits_), sim_s > 0 ? static_cast<double>(waits_) / sim_s : 0.0,
      static_cast<unsigned long long>(reports_));
}

}  // namespace cohort
