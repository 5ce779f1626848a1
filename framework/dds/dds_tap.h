// DdsTap: every sample of one cohort DDS topic, decoded, with its DDS source timestamp: what
// `cohort record` writes to its file. (A DdsReader keeps only the latest sample of each tick,
// which is what a graph's input reads.)
//
// Cyclone's listener thread only takes the received samples and queues them; drain(), on the
// caller's thread, decodes them in arrival order. A sample that does not decode, comes in an
// encapsulation other than XCDR1 little endian, or comes from a writer whose IDL hash differs
// from the type's (reported once per writer as a warning) is counted and dropped; so is a
// sample beyond the queue's capacity between two drains.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "framework/core/msg_type.h"
#include "framework/dds/participant.h"
#include "framework/dds/qos.h"
#include "framework/dds/wakeup.h"

namespace cohort::dds {

class DdsTap {
 public:
  /// Receives one line per problem (a writer of another struct); unset: stderr "warning: ...".
  using Warn = std::function<void(const std::string& message)>;
  /// Receives a good sample: the decoded message (valid during the call) and its DDS source
  /// timestamp [ns] (the producer's run clock for a cohort writer; a foreign writer's own clock).
  using OnSample = std::function<void(const void* msg, std::int64_t source_ns)>;

  /// Reads DDS topic `dds_topic` as `type` with `qos` (a reader asking more than a writer
  /// offers does not match it). `wakeup` (shared by several taps, if wanted) is notified when
  /// samples arrive. Participant, type and wakeup must outlive the tap. Throws
  /// std::runtime_error when Cyclone refuses the topic or reader.
  DdsTap(DdsParticipant& participant, const std::string& dds_topic, const MsgType& type, const DdsQos& qos,
         Wakeup& wakeup, Warn warn = {});
  ~DdsTap();
  DdsTap(const DdsTap&) = delete;
  DdsTap& operator=(const DdsTap&) = delete;

  /// Calls on_sample for each good sample received since the last call, in arrival order.
  void drain(const OnSample& on_sample);

  struct Stats {
    std::uint64_t received = 0;     ///< samples that decoded and were handed on
    std::uint64_t undecodable = 0;  ///< dropped: not a valid encoding of the type
    std::uint64_t refused = 0;      ///< dropped on receipt: encapsulation other than XCDR1 LE
    std::uint64_t other_idl = 0;    ///< dropped: from a writer whose IDL hash differs
    std::uint64_t overflowed = 0;   ///< dropped: more arrived between two drains than the queue holds
    std::uint32_t matched_writers = 0;
    std::uint64_t dropped() const { return undecodable + refused + other_idl + overflowed; }
  };
  Stats stats() const;
  const std::string& dds_topic() const;

  struct Impl;  // defined in dds_tap.cpp

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace cohort::dds
