// The message each process of a split lockstep run publishes on its status topic
// (cohort/lockstep/<process>, framework/dds/lockstep_link.h): where it stands, for its peers.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "framework/core/msg.h"

namespace cohort::dds {

/// Where a process of a split run stands.
enum class RunState : std::uint32_t {
  Joining = 0,   ///< its endpoints exist; it waits until they match its peers'
  Ready = 1,     ///< its endpoints match its peers'; it starts when every peer is Ready
  Running = 2,   ///< between its first tick and its end; steps and samples say how far
  Finished = 3,  ///< ran to the end; steps and samples are final
  Stopped = 4,   ///< stopped before the end (a signal, or a peer that was stopped)
  Failed = 5,    ///< failed (a component threw, a peer is gone)
};

/// The most topics one process may export to other processes (the bound of the sequences).
inline constexpr std::size_t kMaxLockstepExports = 128;

/// A process's status: what lockstep::Report says, and what the start barrier needs.
struct LockstepStatus {
  RunState state = RunState::Joining;
  std::uint64_t run = 0;                                ///< hash of the run (graph, clock, seed); peers agree
  std::array<std::uint8_t, 16> participant{};           ///< GUID of the process's DDS participant
  Bounded<std::uint64_t, kMaxLockstepExports> steps;    ///< per export: steps of its producer done
  Bounded<std::uint64_t, kMaxLockstepExports> samples;  ///< per export: samples published
  FixedString<255> reason;  ///< Failed: why, when a peer made it fail (it names that peer)
  COHORT_MESSAGE("cohort::lockstep::Status", state, run, participant, steps, samples, reason)
};

}  // namespace cohort::dds
