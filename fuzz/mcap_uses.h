// What cohort does with a recording besides reading it, applied to a fuzz input that opened:
// `cohort export --format csv` and `cohort replay FILE --graph G` (entries.h, mcap_file).
#pragma once

#include <cstdint>
#include <map>

#include "framework/record/mcap_reader.h"

namespace cohort::fuzz {

/// Exports every channel as CSV into a scratch directory; every message of a channel (counted
/// in `per_channel`, by channel id) is either a row or counted as undecodable, and every file
/// lies in the directory, which is removed afterwards.
void export_recording(record::McapReader& reader, const std::map<std::uint16_t, std::uint64_t>& per_channel);

/// Replays the first half second of the recording into an estimator fed from its plant and
/// camera channels, seeking back to the start once halfway (a rewind of the ReplaySource). A
/// message that does not decode ends the replay with an error naming it: that is an answer.
void replay_recording(record::McapReader& reader);

}  // namespace cohort::fuzz
