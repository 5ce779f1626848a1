// A DDS domain participant with cohort's configuration: loopback only unless asked.
//
// Configuration, in order: an interface name in DdsOptions::network puts the domain on that
// interface; else CYCLONEDDS_URI, when set, configures it as Cyclone documents; else the domain
// stays on loopback (loopback_config(): `lo` here has no multicast, so discovery is unicast to
// 127.0.0.1 with participant indices, up to 20 participants per host). Nothing leaves the machine
// unless asked.
#pragma once

#include <cstdint>
#include <string>

namespace cohort::dds {

struct DdsOptions {
  std::uint32_t domain = 0;  ///< DDS domain id (0-232: Cyclone derives UDP ports from it)
  std::string network;       ///< network interface to use ("eth0"); empty: see above
  double lease_s = 0.5;      ///< liveliness lease of this participant's writers [s]
  /// Name of this process, carried in the user data of its DdsWriter's writers so that their
  /// readers can say who is gone ("robot_2"); empty: none.
  std::string process;
  /// How long deleting a reliable writer waits for readers to acknowledge what it wrote [s]
  /// (Cyclone's WriterLingerDuration, set in cohort's own configurations); negative: Cyclone's
  /// default (1 s). Applies to the domain, which the first participant of a process creates.
  double writer_linger_s = -1;
};

/// Cyclone configuration (XML) that keeps a domain on loopback.
std::string loopback_config();
/// Cyclone configuration (XML) that puts a domain on one network interface.
std::string network_config(const std::string& interface_name);

/// One participant; its writers and readers must be destroyed before it. Several participants
/// of one process in one domain share the domain (created by the first, deleted with the last).
class DdsParticipant {
 public:
  /// Throws std::runtime_error with Cyclone's reason when the domain or participant cannot be
  /// created (a bad interface name, a misspelt CYCLONEDDS_URI element, a domain id out of range).
  explicit DdsParticipant(const DdsOptions& options);
  ~DdsParticipant();
  DdsParticipant(const DdsParticipant&) = delete;
  DdsParticipant& operator=(const DdsParticipant&) = delete;

  std::int32_t entity() const { return participant_; }  ///< the dds_entity_t
  const DdsOptions& options() const { return options_; }

 private:
  DdsOptions options_;
  std::int32_t participant_ = 0;
};

}  // namespace cohort::dds
