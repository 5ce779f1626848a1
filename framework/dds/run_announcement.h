// Run announcements: each cohort process on DDS tells the domain which run it belongs to (the
// graph file's text, the files read, overrides, seed: the entries of the "cohort.run" metadata
// that `cohort run --record` writes), so that `cohort record` on the network can write the same
// metadata and `cohort info`, `cohort metrics` and `cohort rerun` work on its file.
//
// On the wire (DDS topic "cohort/run", type cohort::dds::RunAnnouncementPart): cohort messages
// are trivially copyable, fixed-size structs, and a graph's text has no fixed size, so the
// announcement is encoded as bytes (little-endian: u32 lengths before strings) and cut into
// parts of at most kAnnouncementPartBytes, each a bounded octet sequence (on the wire a length
// and only the bytes used, so a small graph costs a small sample). Parts of one announcement
// share a random run id. The writer is reliable and transient-local with a history as deep as
// the most parts an announcement may have, so a recorder that starts later still receives every
// part while the announcing process runs.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "framework/core/msg.h"
#include "framework/dds/participant.h"

namespace cohort::dds {

/// The DDS topic of run announcements: one segment under "cohort/", so no channel's topic.
inline constexpr const char* kRunTopic = "cohort/run";
/// Bytes of an announcement per part.
inline constexpr std::size_t kAnnouncementPartBytes = 8192;
/// Parts an announcement may have (512 KiB in all).
inline constexpr std::uint32_t kAnnouncementMaxParts = 64;

/// What a process announces about its run.
struct RunAnnouncement {
  std::string process;                         ///< the graph's process it runs; "" for a whole graph
  std::vector<std::string> files;              ///< every graph file read, top-level first
  std::map<std::string, std::string> entries;  ///< its "cohort.run" metadata entries
  bool operator==(const RunAnnouncement& o) const {
    return process == o.process && files == o.files && entries == o.entries;
  }
};

/// One part of an encoded announcement, as it travels.
struct RunAnnouncementPart {
  std::uint64_t run = 0;    ///< random id of the announcing run, shared by its parts
  std::uint32_t index = 0;  ///< 0-based place of this part
  std::uint32_t count = 0;  ///< parts in the announcement
  Bounded<std::uint8_t, kAnnouncementPartBytes> bytes;
  COHORT_MESSAGE("cohort::dds::RunAnnouncementPart", run, index, count, bytes)
};

/// The announcement as bytes, and back (nullopt for bytes that are not one).
std::vector<std::uint8_t> encode_announcement(const RunAnnouncement& a);
std::optional<RunAnnouncement> decode_announcement(const std::vector<std::uint8_t>& bytes);

/// Publishes one announcement while it lives.
class RunAnnouncer {
 public:
  /// The participant must outlive it. Throws std::runtime_error when the announcement is over
  /// kAnnouncementMaxParts parts or Cyclone refuses the topic or writer.
  RunAnnouncer(DdsParticipant& participant, const RunAnnouncement& announcement);
  ~RunAnnouncer();
  RunAnnouncer(const RunAnnouncer&) = delete;
  RunAnnouncer& operator=(const RunAnnouncer&) = delete;

 private:
  std::int32_t topic_ = 0;
  std::int32_t writer_ = 0;
};

/// Receives the announcements on a domain, also those made before it started.
class RunListener {
 public:
  /// The participant must outlive it. Throws std::runtime_error when Cyclone refuses the reader.
  explicit RunListener(DdsParticipant& participant);
  ~RunListener();
  RunListener(const RunListener&) = delete;
  RunListener& operator=(const RunListener&) = delete;

  /// The announcements completed since the last call, in the order their last part arrived.
  std::vector<RunAnnouncement> take();
  /// Parts dropped: undecodable, inconsistent with their run's other parts, or announcements
  /// whose bytes do not decode.
  std::uint64_t bad_parts() const { return bad_; }

  struct Shared;  // what the listener thread fills (defined in run_announcement.cpp)

 private:
  std::int32_t topic_ = 0;
  std::int32_t reader_ = 0;
  std::unique_ptr<Shared> shared_;
  std::map<std::uint64_t, std::vector<std::optional<std::vector<std::uint8_t>>>> pending_;  // run -> parts
  std::uint64_t bad_ = 0;
};

}  // namespace cohort::dds
