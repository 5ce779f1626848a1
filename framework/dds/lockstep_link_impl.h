// The state of a LockstepLink (internal to framework/dds): its endpoints, what it knows of its
// peers and the thread that decides when a lost peer is gone. lockstep_link.cpp creates the
// endpoints and carries samples, lockstep_peers.cpp follows the peers' statuses and liveliness,
// lockstep_barrier.cpp is the start barrier.
#pragma once

#include <dds/dds.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "framework/dds/lockstep_link.h"
#include "framework/dds/matched.h"

namespace cohort::dds {

struct LockstepLink::Impl {
  struct Export {
    std::string dds_topic;
    std::vector<std::string> consumers;
    dds_entity_t topic = 0;
    dds_entity_t writer = 0;
    std::uint64_t sent = 0;  // loop thread
  };
  struct Import {
    Impl* link = nullptr;
    std::size_t index = 0;
    std::string dds_topic;
    std::string producer;
    const MsgType* type = nullptr;
    dds_entity_t topic = 0;
    dds_entity_t reader = 0;
    std::atomic<dds_instance_handle_t> writer{0};  // the producer's writer, set by the barrier
    std::mutex mutex;                              // scratch, for Cyclone's threads
    std::unique_ptr<Slot> scratch;
    std::atomic<std::uint64_t> received{0};
    std::atomic<std::uint64_t> foreign{0};
  };
  struct Peer {
    Impl* link = nullptr;
    std::string name;
    std::string dds_topic;
    dds_entity_t topic = 0;
    dds_entity_t reader = 0;
    // Under Impl::mutex.
    bool seen = false;
    LockstepStatus latest;
    bool lost = false;
  };

  Impl(DdsParticipant& p, LinkPlan pl, LinkHandlers h);
  ~Impl();

  // lockstep_link.cpp
  void create_exports();
  void create_imports();
  void create_status();
  void publish(RunState state);
  void got_sample(Import& im, const ddsi_serdata* data, const dds_sample_info_t& info);
  // lockstep_peers.cpp
  void got_status(Peer& peer, const LockstepStatus& s);
  void lost(Peer& peer);
  void watch();  // the watcher thread's body
  void fail(const std::string& why);
  std::string failure() const;
  // lockstep_barrier.cpp
  std::vector<std::string> unmatched();  // processes whose endpoints do not match yet (loop thread)

  DdsParticipant& participant;
  LinkPlan plan;
  LinkHandlers handlers;
  std::vector<std::string> peer_names;
  Guid self{};
  std::vector<std::unique_ptr<Export>> exports;
  std::vector<std::unique_ptr<Import>> imports;
  std::vector<std::unique_ptr<Peer>> peers;
  dds_entity_t status_topic = 0;
  dds_entity_t status_writer = 0;
  LockstepStatus own;  // loop thread
  std::uint64_t reports = 0;

  mutable std::mutex mutex;  // peers' statuses, the failure, the watcher's deadlines
  std::condition_variable changed;
  std::string failed_why;
  std::atomic<bool> failed{false};
  std::deque<std::pair<std::chrono::steady_clock::time_point, Peer*>> deadlines;
  bool quit = false;
  std::thread watcher;
};

/// How long after a peer is lost without a final status it counts as gone.
inline constexpr std::chrono::milliseconds kLossGrace{250};

}  // namespace cohort::dds
