// TopicDiscovery: the writers on a DDS domain, as Cyclone's built-in DCPSPublication topic
// reports them (topic and type names, offered QoS, user data), for `cohort record`, which reads
// every cohort topic it finds.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "framework/dds/participant.h"
#include "framework/dds/qos.h"

namespace cohort::dds {

struct DiscoveredWriter {
  std::string topic;                      ///< DDS topic name, e.g. "cohort/plant/states"
  std::string type_name;                  ///< its type's name, e.g. "cohort::msgs::TeamStates"
  DdsQos qos;                             ///< what it offers (depth: its keep-last history)
  std::optional<std::uint64_t> idl_hash;  ///< cohort's IDL hash; nullopt for a foreign writer
};

class TopicDiscovery {
 public:
  /// The participant must outlive it. Throws std::runtime_error when Cyclone refuses the reader.
  explicit TopicDiscovery(DdsParticipant& participant);
  ~TopicDiscovery();
  TopicDiscovery(const TopicDiscovery&) = delete;
  TopicDiscovery& operator=(const TopicDiscovery&) = delete;

  /// The writers discovered since the last call, each once (those that existed before this
  /// object too). Never blocks.
  std::vector<DiscoveredWriter> take();

 private:
  std::int32_t reader_ = 0;
};

}  // namespace cohort::dds
