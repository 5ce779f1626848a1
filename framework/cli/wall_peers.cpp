#include "framework/cli/wall_peers.h"

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "framework/cli/processes.h"
#include "framework/dds/lockstep_link.h"
#include "framework/dds/participant.h"
#include "framework/exec/lockstep.h"

namespace cohort {

WallPeers::WallPeers(const DdsRunArgs& dds_args, const GraphSpec& whole, const std::string& process,
                     const Registry& registry, const StopOnSignal& signals)
    : signals_(signals) {
  const lockstep::Plan plan = lockstep::make_plan(with_main_process(whole), process, registry);
  dds::LinkPlan p;
  p.process = process;
  p.peers = plan.senders;
  for (const std::string& r : plan.receivers) p.peers.push_back(r);
  p.run = run_hash(whole);
  p.rejoin = true;
  dds::DdsOptions o;
  o.domain = dds_args.domain;
  o.network = dds_args.network;
  participant_ = std::make_unique<dds::DdsParticipant>(o);
  dds::LinkHandlers h;
  h.fail = [](const std::string& why) { std::fprintf(stderr, "warning: %s\n", why.c_str()); };
  h.stopped = [this](const std::string&) { signals_.request(); };
  h.rejoined = [](const std::string& peer) {
    std::fprintf(stderr, "process %s rejoined the run\n", peer.c_str());
  };
  // A process this one reads from is reported gone by the bridge's readers, with the time
  // ("dds: robot_2 gone ..."); only the others are told here, so each loss is said once.
  h.lost = [read_from = plan.senders](const std::string& peer) {
    if (std::find(read_from.begin(), read_from.end(), peer) != read_from.end()) return;
    std::fprintf(
        stderr,
        "warning: process %s is gone (its DDS liveliness lapsed: killed, or no longer reachable); the run "
        "goes on\n",
        peer.c_str());
  };
  link_ = std::make_unique<dds::LockstepLink>(*participant_, std::move(p), std::move(h));
}

WallPeers::~WallPeers() = default;

bool WallPeers::start(double timeout_s) {
  return link_->start(std::chrono::milliseconds(static_cast<long long>(timeout_s * 1e3)), signals_.flag());
}

void WallPeers::finish(dds::RunState end) {
  link_->finish(end, {}, {}, std::chrono::milliseconds(200));
}

}  // namespace cohort
