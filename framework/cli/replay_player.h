// The dry replay's loop (`cohort replay FILE` without --graph): the recording's messages in log
// time order, released when wall time since the start reaches their time / rate, through the
// reader's time window and channel filter (seeking by the chunk index). The executor's run loop
// runs graphs; a dry replay has no graph, so this is the one other loop, and it takes the same
// gate (core/run_gate.h): pause, step (one message), rate and seek, from the live server.
//
// A seek to t: every message up to t is released at once (as fast as they can be read), starting
// over from the window's start when t lies behind the last message released; the gate is then
// consulted again before the next message.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>

#include "framework/core/run_gate.h"
#include "framework/record/mcap_reader.h"

namespace cohort {

struct PlayOptions {
  double rate = 1;    ///< recorded seconds per wall second; 0: as fast as possible
  bool loop = false;  ///< start over at the end until stopped
  const std::atomic<bool>* stop = nullptr;
  std::function<GateAction(double& rate)> gate;  ///< consulted before each message when set
  /// Each message released, with its time [ns] (log time - origin).
  std::function<void(const record::Message& m, std::int64_t time_ns)> on_message;
  /// A seek went back, or a loop starts over: what follows is released again from the window's
  /// start.
  std::function<void()> on_rewind;
};

/// Per channel: messages released and the first and last log times [ns].
struct PlayedChannel {
  std::uint64_t count = 0;
  std::uint64_t first_ns = 0, last_ns = 0;
};

struct PlayResult {
  std::map<std::uint16_t, PlayedChannel> channels;
  double worst_late_s = 0;  ///< the latest a paced release came [s]
  double wall_s = 0;
};

class ReplayPlayer {
 public:
  /// Plays the messages `window` selects; times are log time - origin_ns. The reader must
  /// outlive the player.
  ReplayPlayer(record::McapReader& reader, record::ReadOptions window, std::uint64_t origin_ns);

  /// Time of the next message to release, or of the last released when none is left [ns].
  std::int64_t next_ns() const;
  PlayResult run(const PlayOptions& o);

 private:
  void restart();  // the cursor at the window's start
  void release(const PlayOptions& o, PlayResult& r);
  void seek_to(std::int64_t t_ns, const PlayOptions& o, PlayResult& r);
  std::int64_t time_of(const record::Message& m) const {
    return static_cast<std::int64_t>(m.log_time - origin_ns_);
  }

  record::McapReader& reader_;
  record::ReadOptions window_;
  std::uint64_t origin_ns_;
  std::optional<record::MessageCursor> cursor_;
  const record::Message* next_ = nullptr;
  std::int64_t released_ns_ = -1;  // time of the last message released, -1: none yet
};

}  // namespace cohort
