// Quality of service of cohort's DDS topics, per kind of delivery (framework/core/delivery.h).
#pragma once

#include <cstdint>

#include "framework/core/delivery.h"

namespace cohort::dds {

/// The QoS settings cohort uses; both ends of a topic use the same (a reader asking for more
/// than a writer offers does not match it).
struct DdsQos {
  bool reliable = false;         ///< reliable (retransmit) rather than best effort
  bool transient_local = false;  ///< a late-joining reader receives the writer's history
  std::int32_t depth = 1;        ///< keep-last depth of writer and reader history [samples]
};

/// The settings of a kind of delivery:
/// - State: best effort, volatile, keep last 1. A newer sample replaces an older one, so
///   retransmitting a lost one would only delay its successor (measured under 20 % loss:
///   reliable keeps the median, p99 ~200 ms).
/// - ReliableState: reliable, volatile, keep last 1.
/// - Latched: reliable, transient-local, keep last 1.
/// - Event: reliable, transient-local, keep last 16.
DdsQos dds_qos(Delivery d);

}  // namespace cohort::dds
