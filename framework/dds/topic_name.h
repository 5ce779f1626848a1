// DDS topic names of cohort channels.
//
// A channel "component.port" is published on the DDS topic "cohort/<component>/<port>", named
// after its producer so that every reader finds it without configuration. Cyclone accepts only
// letters, digits, '_' and '/' in topic names (and no digit first), while component names may
// also hold '-': each '-' of the component becomes '/'. Port names hold neither '-' nor '/', so
// the last segment is always the port and the mapping is one to one.
#pragma once

#include <optional>
#include <string>

namespace cohort::dds {

/// The DDS topic of channel "component.port", e.g. "robot-1.pose" -> "cohort/robot/1/pose".
/// Throws std::invalid_argument for a name that is not component.port of letters, digits, '_'
/// (and '-' in the component).
std::string dds_topic_name(const std::string& channel);

/// The channel a DDS topic named by dds_topic_name carries ("cohort/robot/1/pose" ->
/// "robot-1.pose"); nullopt for any other topic name (another application's, or one of
/// cohort's own such as the run announcements' "cohort/run", which has a single segment).
std::optional<std::string> channel_of_dds_topic(const std::string& dds_topic);

}  // namespace cohort::dds
