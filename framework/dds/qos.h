// Quality of service of cohort's DDS topics, per kind of data.
#pragma once

#include <cstdint>

namespace cohort::dds {

/// What a topic carries, which decides its defaults.
enum class DdsKind {
  /// Latest-value state (poses, estimates, commands): best effort, keep the last sample only,
  /// volatile. A newer sample replaces an older one, so retransmitting a lost one would only
  /// delay its successor (measured under 20 % loss: reliable keeps the median, p99 ~200 ms).
  State,
  /// Events that must not be lost (mode switches): reliable, transient-local so a late joiner
  /// gets the recent ones, keep the last 16.
  Event,
};

/// The QoS settings cohort uses; both ends of a topic use the same.
struct DdsQos {
  bool reliable = false;         ///< reliable (retransmit) rather than best effort
  bool transient_local = false;  ///< a late-joining reader receives the writer's history
  std::int32_t depth = 1;        ///< keep-last depth of writer and reader history [samples]
};

/// The defaults of a kind (see DdsKind).
DdsQos default_qos(DdsKind kind);

}  // namespace cohort::dds
