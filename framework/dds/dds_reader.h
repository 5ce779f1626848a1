// DdsReader: a source that provides a graph's external channels from DDS topics.
//
// Each fed channel "component.port" reads the DDS topic its producer writes (dds_topic_name),
// typed by the inlet's message type. Cyclone's listener threads only take the received samples
// and queue them, under a mutex, on their channel; before each tick (advance_to) the loop thread
// checks and decodes what was queued and stages the latest good sample in the channel's inlet,
// stamped with the tick's time (its arrival). A sample that does not decode (short, malformed,
// or from a writer of another struct) is dropped and counted per channel and never reaches a
// component; a writer whose IDL hash differs from the channel's is reported once as a warning
// and its samples are counted and dropped. Writers that carry no hash (programs built by idlc)
// are read when their samples decode. A writer offering less than the channel's QoS asks (best
// effort for reliable, volatile for transient-local) does not match, so none of its samples
// arrive: that is reported once as a warning too. The writers' liveliness changes are queued the
// same way and judged before each tick by a WriterPresence: a process whose writers all lost
// their liveliness is reported gone in one line, and back when one of its writers is alive again.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "framework/core/io.h"
#include "framework/dds/participant.h"
#include "framework/dds/qos.h"
#include "framework/dds/wakeup.h"
#include "framework/dds/writer_presence.h"

namespace cohort::dds {

class DdsReader final : public Source {
 public:
  /// Receives one line per problem found while reading (a writer of another struct or of
  /// weaker QoS); unset:
  /// printed to stderr as "warning: ...".
  using Warn = std::function<void(const std::string& message)>;
  /// Receives the line of each writing process seen gone or back (WriterPresence::Note); unset:
  /// printed to stderr.
  using Note = WriterPresence::Note;

  /// The participant must outlive the reader.
  explicit DdsReader(DdsParticipant& participant, Warn warn = {}, Note note = {});
  ~DdsReader() override;
  DdsReader(const DdsReader&) = delete;
  DdsReader& operator=(const DdsReader&) = delete;

  /// Feeds `inlet` (which must outlive the reader) from its channel's DDS topic, with `qos`
  /// (that of the topic's writers). Throws std::runtime_error when Cyclone refuses the topic or
  /// reader.
  void feed(Inlet& inlet, const DdsQos& qos);
  /// The same with dds_qos of the inlet's message type's delivery (MsgType::delivery).
  void feed(Inlet& inlet);

  /// Stages in each inlet the latest good sample received since the last call, stamped now_ns.
  void advance_to(std::int64_t now_ns) override;

  /// Waits until a sample has arrived on some channel since the last advance_to, at most
  /// `timeout`, spinning for up to `spin` before sleeping (see Wakeup); true if one has (to
  /// step a graph when its inputs change).
  bool wait(std::chrono::nanoseconds timeout, std::chrono::nanoseconds spin = std::chrono::nanoseconds(0));

  struct Stats {
    std::string channel;              ///< "component.port"
    std::string dds_topic;            ///< "cohort/component/port"
    std::uint64_t received = 0;       ///< samples that decoded (the latest of a tick is staged)
    std::uint64_t undecodable = 0;    ///< dropped: not a valid encoding of the channel's type
    std::uint64_t refused = 0;        ///< dropped on receipt: encapsulation other than XCDR1 LE
    std::uint64_t other_idl = 0;      ///< dropped: from a writer whose IDL hash differs
    std::uint64_t superseded = 0;     ///< more than the queue held between two ticks (oldest left)
    std::uint32_t incompatible = 0;   ///< writers not matched: they offer less than the QoS asked
    std::uint32_t alive_writers = 0;  ///< writers alive now (liveliness)
    std::uint32_t matched_writers = 0;
    /// Samples dropped because they were bad (not the superseded ones).
    std::uint64_t dropped() const { return undecodable + refused + other_idl; }
  };
  /// Per fed channel, in feed order.
  std::vector<Stats> stats() const;
  /// How often each writing process was seen gone and back (those ever gone).
  std::vector<WriterPresence::Count> presence() const { return presence_.counts(); }

  struct Channel;  // one fed channel (defined in dds_reader.cpp)

 private:
  void process(Channel& c, std::int64_t now_ns);
  struct WriterInfo;
  const WriterInfo& writer_info(Channel& c, std::uint64_t publication);
  void track_liveliness(Channel& c, std::int64_t now_ns);
  void check_incompatible(Channel& c);
  DdsParticipant& participant_;
  Warn warn_;
  WriterPresence presence_;
  std::vector<std::unique_ptr<Channel>> channels_;
  std::unique_ptr<Wakeup> wakeup_;
};

}  // namespace cohort::dds
