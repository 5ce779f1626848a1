// ReplaySource: provides a graph's external channels from a recording (`cohort replay FILE
// --graph G`, and `cohort rerun`), as a Source registered with the executor.
//
// Each external channel the graph reads is fed from the recording's channel of the same topic:
// before each tick (advance_to) every message logged up to the tick is decoded from CDR into the
// channel's inlet, stamped with its recorded time; the executor then publishes it where its
// producer stands in the tick (framework/core/io.h), so an input reads the latest sample at or
// before the tick, as live.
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
#include <utility>
#include <vector>

#include "framework/core/io.h"
#include "framework/record/mcap_reader.h"

namespace cohort::record {

/// Every channel of the recording as (topic, schema name), "" for a channel without a schema:
/// what it can provide to a graph's external channels (LoadOptions::external).
std::vector<std::pair<std::string, std::string>> recorded_channels(const McapReader& reader);

/// Log time [ns] of graph time 0 for a replay of this recording: 0 when it holds the cohort.run
/// metadata of a cohort run, else the first message's log time.
std::uint64_t time_origin(const McapReader& reader);

class ReplaySource final : public cohort::Source {
 public:
  /// The reader must outlive the source; origin_ns is the log time of graph time 0.
  ReplaySource(McapReader& reader, std::uint64_t origin_ns);

  /// Feeds `inlet` (which must outlive the source) from the recording's channel of the same
  /// topic; false when the recording has no such channel.
  bool feed(Inlet& inlet);

  /// Starts reading the fed channels from graph time start_ns to end_ns inclusive [ns]; nothing
  /// when end_ns < 0. Each channel begins holding its latest message logged before start_ns, as a
  /// live input would (a channel published once a second is there from the first tick); earlier
  /// messages are not replayed.
  void start(std::int64_t start_ns, std::int64_t end_ns);

  /// Decodes into their inlets every message logged at or before graph time now_ns [ns] not yet
  /// injected. Throws std::runtime_error naming the channel and time of an undecodable message.
  void advance_to(std::int64_t now_ns) override;
  /// Starts again as start(start_ns, the end last given) did, the counts of injected messages
  /// back to 0 (a seek backwards: the executor has reset the inlets).
  bool rewind(std::int64_t start_ns) override;

  /// Graph time of the next message to inject [ns], or nullopt when none is left.
  std::optional<std::int64_t> next_ns() const;

  struct Fed {
    std::string topic;
    std::uint16_t channel = 0;
    Slot* slot = nullptr;        ///< the inlet's staging slot
    std::uint64_t injected = 0;  ///< messages decoded so far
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
  std::int64_t end_ns_ = -1;  // as start() was given
};

}  // namespace cohort::record
