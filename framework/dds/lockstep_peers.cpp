// LockstepLink: the peers' statuses and liveliness, and the thread that decides that a lost peer
// is gone.
#include <vector>

#include "framework/dds/lockstep_link_impl.h"

namespace cohort::dds {
namespace {

bool is_final(RunState s) {
  return s == RunState::Finished || s == RunState::Stopped || s == RunState::Failed;
}

std::vector<std::uint64_t> values(const Bounded<std::uint64_t, kMaxLockstepExports>& b) {
  return std::vector<std::uint64_t>(b.begin(), b.end());
}

}  // namespace

void LockstepLink::Impl::got_status(Peer& peer, const LockstepStatus& s) {
  bool twin = false;      // two writers of one status topic: two processes started under one name
  bool rejoined = false;  // a peer restarted under a new participant
  {
    std::lock_guard<std::mutex> lock(mutex);
    const bool other = peer.seen && peer.latest.participant != s.participant;
    twin = other && !plan.rejoin && !peer.lost;
    rejoined = other && !twin;
    if (!twin) {
      if (rejoined) peer.lost = false;
      peer.seen = true;
      peer.latest = s;
    }
  }
  changed.notify_all();
  if (twin) {
    fail("two processes call themselves '" + peer.name + "'; each process of a split run needs its own name");
    return;
  }
  if (rejoined && handlers.rejoined) handlers.rejoined(peer.name);
  if ((s.state == RunState::Running || s.state == RunState::Finished) && handlers.progress)
    handlers.progress(peer.name, values(s.steps), values(s.samples));
  if (s.state == RunState::Stopped && handlers.stopped) handlers.stopped(peer.name);
  if (s.state == RunState::Failed)
    fail("process " + peer.name + " failed" + (s.reason.view().empty() ? "" : ": " + s.reason.str()));
}

void LockstepLink::Impl::lost(Peer& peer) {
  {
    std::lock_guard<std::mutex> lock(mutex);
    if (peer.lost || (peer.seen && is_final(peer.latest.state))) return;
    peer.lost = true;
    deadlines.emplace_back(std::chrono::steady_clock::now() + kLossGrace, &peer);
  }
  changed.notify_all();
}

void LockstepLink::Impl::watch() {
  std::unique_lock<std::mutex> lock(mutex);
  while (!quit) {
    if (deadlines.empty()) {
      changed.wait(lock);
      continue;
    }
    const auto [when, peer] = deadlines.front();
    if (std::chrono::steady_clock::now() < when) {
      changed.wait_until(lock, when);
      continue;
    }
    deadlines.pop_front();
    if (!peer->lost) continue;                                 // it came back (restarted)
    if (peer->seen && is_final(peer->latest.state)) continue;  // its final status came after all
    if (handlers.lost) {
      const std::string name = peer->name;
      lock.unlock();
      handlers.lost(name);
      lock.lock();
      continue;
    }
    const std::string why =
        "process " + peer->name + " is gone (its DDS liveliness lapsed: killed, or no longer reachable)";
    lock.unlock();
    fail(why);
    lock.lock();
  }
}

void LockstepLink::Impl::fail(const std::string& why) {
  {
    std::lock_guard<std::mutex> lock(mutex);
    if (!failed_why.empty()) return;
    failed_why = why;
    failed.store(true, std::memory_order_release);
  }
  changed.notify_all();
  if (handlers.fail) handlers.fail(why);
}

std::string LockstepLink::Impl::failure() const {
  std::lock_guard<std::mutex> lock(mutex);
  return failed_why;
}

}  // namespace cohort::dds
