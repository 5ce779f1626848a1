#include "framework/cli/lockstep_run.h"

#include <chrono>
#include <cstdio>

#include "framework/cli/lockstep_exports.h"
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

LockstepRun::LockstepRun(const DdsRunArgs& dds_args, const GraphSpec& whole, const std::string& process,
                         const Registry& registry, Executor& ex, const StopOnSignal& signals)
    : signals_(signals) {
  const GraphSpec tagged = with_main_process(whole);
  plan_ = lockstep::make_plan(tagged, process, registry);
  dds::DdsOptions o;
  o.domain = dds_args.domain;
  o.network = dds_args.network;
  // finish() waits for the peers' acknowledgements itself; lingering in the writers' deletion
  // would only hold a failed process up for a second per writer that a lost peer never acked.
  o.writer_linger_s = 0;
  participant_ = std::make_unique<dds::DdsParticipant>(o);
  exports_ = std::make_unique<LockstepExports>(
      ex, plan_, consumer_reads(tagged, registry, plan_.exports),
      [this](std::size_t i, const Slot& s) { link_->send(i, s); }, [this] { tell_peers(); });
  outbox_ = std::make_unique<lockstep::Outbox>(
      ex, plan_, [this](std::size_t i, const Slot& s) { exports_->published(i, s); });
  inbox_ = std::make_unique<lockstep::Inbox>(
      ex, plan_,
      [this] {  // the rule's report before a wait, when it says more than the samples sent
        ++waits_;
        exports_->before_wait();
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
  ex.add_source(*exports_);
}

LockstepRun::~LockstepRun() = default;

void LockstepRun::tell_peers() {
  link_->report(outbox_->report().steps, exports_->sent());
  ++reports_;
}

bool LockstepRun::start(double timeout_s) {
  const auto timeout = std::chrono::milliseconds(static_cast<long long>(timeout_s * 1e3));
  return link_->start(timeout, signals_.flag());
}

void LockstepRun::finish(dds::RunState end) {
  // A failed or stopped run tells the peers that still listen; a lost one never acknowledges.
  const auto timeout = std::chrono::milliseconds(end == dds::RunState::Finished ? 5000 : 200);
  if (!link_->finish(end, outbox_->report().steps, exports_->sent(), timeout) &&
      end == dds::RunState::Finished)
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
      "times (%.1f per simulated second); %llu reports sent; %llu samples nobody reads left out\n",
      plan_.process.c_str(), static_cast<unsigned long long>(s.sent), plan_.exports.size(),
      static_cast<unsigned long long>(s.received), plan_.imports.size(),
      static_cast<unsigned long long>(waits_), sim_s > 0 ? static_cast<double>(waits_) / sim_s : 0.0,
      static_cast<unsigned long long>(reports_), static_cast<unsigned long long>(exports_->dropped()));
}

}  // namespace cohort
