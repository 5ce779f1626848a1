// ReplaySource: feeds a graph's inputs from a recording (`cohort replay FILE --graph G`).
//
// Each recorded channel the graph reads gets slots of the replay's own, which the caller
// connects to the inputs the channel feeds (Context::connect_input), as an output slot is shared
// by its consumers. Before each tick the caller calls advance_to(now): every message logged up
// to that time is decoded from CDR into its channel's slot, stamped with its recorded time, so an
// input reads the latest sample published at or before the tick, the same rule as live.
//
// Within a tick, a recorded producer takes the place of a component with direct feedthrough
// (as the cameras, estimators and controllers are): the components without feedthrough step
// before it and see the sample of the previous tick, the others after it and see the sample
// stamped at the tick. So each channel has two slots, `at` (the latest sample stamped at or
// before the tick) for consumers with direct feedthrough and `before` (stamped before the tick)
// for consumers without. This is what the recorded run saw whenever the producer had direct
// feedthrough, or had none and came after the consumer in file order (the team's plant comes
// after the robots); only a producer without feedthrough stepping before a consumer without
// feedthrough would differ by one tick.
//
// Messages are read in log-time order through one cursor over the wanted channels and window,
// which seeks to the first chunk of the window through the chunk index and holds only the chunks
// that overlap in time, so a long recording is streamed, not loaded.
//
// Graph time t [ns] is log time origin + t: the origin is 0 for a recording made by cohort (its
// log times are the recorded run's simulated clock, so replayed and original stamps coincide)
// and the first message's log time for any other file (see time_origin()).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "framework/core/msg_type.h"
#include "framework/record/mcap_reader.h"

namespace cohort::record {

/// Log time [ns] of graph time 0 for a replay of this recording: 0 when it holds the cohort.run
/// metadata of a cohort run, else the first message's log time.
std::uint64_t time_origin(const McapReader& reader);

class ReplaySource {
 public:
  /// The reader must outlive the source; origin_ns is the log time of graph time 0.
  ReplaySource(McapReader& reader, std::uint64_t origin_ns);

  /// The slot that carries recorded channel `topic` as messages of `type` to a consumer with
  /// direct feedthrough (the sample stamped at the tick) or without it (before_tick: the sample
  /// before the tick); the same slots for every call with that topic. nullptr when the recording
  /// has no such channel, or type is null and the channel is not fed yet.
  const Slot* feed(const std::string& topic, const MsgType* type, bool before_tick = false);

  /// Starts reading the fed channels from graph time start_ns to end_ns inclusive [ns]; nothing
  /// when end_ns < 0. Each channel begins holding its latest message logged before start_ns, as a
  /// live input would (a channel published once a second is there from the first tick); earlier
  /// messages are not replayed.
  void start(std::int64_t start_ns, std::int64_t end_ns);

  /// Decodes into their slots every message logged at or before graph time now_ns [ns] not yet
  /// injected. Throws std::runtime_error naming the channel and time of an undecodable message.
  void advance_to(std::int64_t now_ns);

  /// Graph time of the next message to inject [ns], or nullopt when none is left.
  std::optional<std::int64_t> next_ns() const;

  struct Fed {
    std::string topic;
    std::uint16_t channel = 0;
    std::unique_ptr<Slot> at;      ///< latest sample stamped at or before the tick
    std::unique_ptr<Slot> before;  ///< latest sample stamped before the tick
    std::uint64_t injected = 0;    ///< messages decoded so far
  };
  const std::vector<Fed>& fed() const { return fed_; }

 private:
  void pull();                        // reads the next wanted message into pending_
  void prime(std::int64_t start_ns);  // loads each channel's latest message before start_ns
  void decode(Fed& f, const std::uint8_t* data, std::size_t size, std::int64_t stamp);
  McapReader& reader_;
  std::uint64_t origin_ns_;
  std::vector<Fed> fed_;
  std::vector<int> by_channel_;  // channel id -> index in fed_, -1 if not fed
  std::optional<MessageCursor> cursor_;
  const Message* pending_ = nullptr;
};

}  // namespace cohort::record
