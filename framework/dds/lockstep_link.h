// LockstepLink: the DDS transport of one process of a split run in lockstep (the rule is
// framework/exec/lockstep.h; this file knows only what it carries).
//
// - An exported topic "component.port" is the DDS topic cohort/<component>/<port>
//   (dds_topic_name): reliable, keep-all, volatile, each sample's stamp as its source timestamp,
//   so nothing is lost or reordered. On a consumer, Cyclone's thread decodes each sample and
//   hands it to LinkHandlers::sample; only the producing process's writer is heard.
// - Each process publishes its status (LockstepStatus: its lockstep report and its state) on
//   cohort/lockstep/<process>: reliable, transient-local, keep-last 1, so a peer that matches late
//   still gets the latest.
// - start() is the start barrier: each process publishes Joining, waits until every endpoint it
//   has matches the endpoints of the peers it talks to on its side (peers told apart by the
//   participant GUID in their status, so a recorder listening in does not count), publishes
//   Ready, and returns when every peer is Ready. Every reader therefore exists on both sides
//   before its first sample is written. A peer that runs another graph, clock or seed (the run
//   hash), two processes of one name, and a writer of another IDL are errors.
// - A peer that publishes Failed, or is lost (its liveliness lease lapses, its participant goes)
//   before a final status, is reported through LinkHandlers::fail, a quarter of a second after
//   the loss so that a final status in flight still counts; one that publishes Stopped through
//   LinkHandlers::stopped. A peer counts as lost when none of its status writers is alive (a
//   restarted peer's new one may be alive before the old one's lease has lapsed).
//
// With no topics (LinkPlan::peers only), the link is the start barrier and peer watch of a
// wall-clock split run, whose data the DDS bridge carries.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "framework/core/msg_type.h"
#include "framework/dds/lockstep_status.h"
#include "framework/dds/participant.h"

namespace cohort::dds {

/// A topic one process writes and others read.
struct LinkTopic {
  std::string channel;                 ///< "component.port"
  const MsgType* type = nullptr;       ///< its message type
  std::string producer;                ///< the process that writes it
  std::vector<std::string> consumers;  ///< the processes that read it
};

/// What one process carries: the same split on every process.
struct LinkPlan {
  std::string process;             ///< this process
  std::vector<LinkTopic> exports;  ///< written here, in the order of the status' steps and samples
  std::vector<LinkTopic> imports;  ///< read here
  /// Further processes to wait for and watch (the producers of the imports and the consumers of
  /// the exports are peers anyway): a wall-clock run carries no topics here.
  std::vector<std::string> peers;
  std::uint64_t run = 0;  ///< hash of the run (graph, clock, seed): every process has the same
  /// A peer's name heard from a new participant is that peer restarted (LinkHandlers::rejoined),
  /// not a second process of that name (an error): a wall-clock run, where a process may restart.
  bool rejoin = false;
};

/// Called from Cyclone's threads.
struct LinkHandlers {
  /// A sample of imports[import] stamped stamp_ns [ns]; msg points at a message of its type,
  /// valid during the call.
  std::function<void(std::size_t import, std::int64_t stamp_ns, const void* msg)> sample;
  /// A peer's progress (its status' steps and samples, per its exports).
  std::function<void(const std::string& peer, const std::vector<std::uint64_t>& steps,
                     const std::vector<std::uint64_t>& samples)>
      progress;
  /// The run cannot go on, and why (a peer failed or is gone, a sample did not decode).
  std::function<void(const std::string& why)> fail;
  /// A peer was stopped before the end of the run.
  std::function<void(const std::string& peer)> stopped;
  /// A peer came back under a new participant (LinkPlan::rejoin).
  std::function<void(const std::string& peer)> rejoined;
  /// A peer is gone (lost before its final status). When set, it is told here instead of
  /// through `fail`, and the link goes on (a wall-clock run, where the team works without it).
  std::function<void(const std::string& peer)> lost;
};

class LockstepLink {
 public:
  /// Creates every topic, writer and reader, and a thread that watches for lost peers. The
  /// participant must outlive the link. Throws std::runtime_error when Cyclone refuses one, or
  /// when the plan exports more than kMaxLockstepExports topics.
  LockstepLink(DdsParticipant& participant, LinkPlan plan, LinkHandlers handlers);
  ~LockstepLink();
  LockstepLink(const LockstepLink&) = delete;
  LockstepLink& operator=(const LockstepLink&) = delete;

  /// The processes this one talks to, in order of first appearance in the plan.
  const std::vector<std::string>& peers() const;

  /// The start barrier (see the file comment), at most `timeout`. Returns false when *stop was
  /// set meanwhile; throws std::runtime_error naming the processes not seen on a timeout, and on
  /// the errors above.
  bool start(std::chrono::milliseconds timeout, const std::atomic<bool>* stop);

  /// Loop thread: writes a sample of exports[i] stamped sample.stamp_ns. Throws
  /// std::runtime_error when the run has failed or the write does not go through.
  void send(std::size_t i, const Slot& sample);

  /// Loop thread: publishes this process's progress (state Running).
  void report(const std::vector<std::uint64_t>& steps, const std::vector<std::uint64_t>& samples);

  /// Publishes the final status (Finished, Stopped or Failed, with the failure this link saw as
  /// its reason) and waits at most `timeout` until
  /// the peers have acknowledged it and, when Finished, every sample written; false if they did
  /// not all.
  bool finish(RunState end, const std::vector<std::uint64_t>& steps,
              const std::vector<std::uint64_t>& samples, std::chrono::milliseconds timeout);

  struct Stats {
    std::uint64_t sent = 0;      ///< samples written
    std::uint64_t received = 0;  ///< samples handed to LinkHandlers::sample
    std::uint64_t foreign = 0;   ///< samples dropped: from a writer other than the producing process's
    std::uint64_t reports = 0;   ///< statuses published
  };
  Stats stats() const;

  struct Impl;  // defined in lockstep_link_impl.h

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace cohort::dds
