// Formation mode: track the target (cost 18) or follow a leader (cost 19).
#pragma once

#include <cstdint>

#include "framework/core/delivery.h"
#include "framework/core/msg.h"

namespace cohort::msgs {

enum class FormationMode : std::int32_t {
  Track = 0,   ///< a target is seen: cost (18)
  Follow = 1,  ///< no target: followers use cost (19), the leader searches
};

/// The mode a robot acts in now.
struct Mode {
  std::int32_t robot_id = 0;
  /// Not named `mode`: IDL identifiers are case-insensitive, and idlc refuses a member named as
  /// its struct.
  FormationMode formation = FormationMode::Track;
  std::int32_t leader_id = 0;  ///< meaningful in Follow
  double stamp = 0;            ///< [s]
  COHORT_MESSAGE("cohort::msgs::Mode", robot_id, formation, leader_id, stamp)
};

/// A switch between modes, published when it happens. An event across processes: one lost
/// would be lost for good (nothing repeats it), and a robot that starts late needs the switches
/// already made.
struct ModeSwitch {
  static constexpr Delivery kDelivery = Delivery::Event;
  std::int32_t robot_id = 0;
  double time = 0;  ///< [s]
  FormationMode from = FormationMode::Track;
  FormationMode to = FormationMode::Track;
  std::int32_t leader_id = 0;
  FixedString<47> reason;  ///< e.g. "target lost", "leader silent"
  COHORT_MESSAGE("cohort::msgs::ModeSwitch", robot_id, time, from, to, leader_id, reason)
};

}  // namespace cohort::msgs
