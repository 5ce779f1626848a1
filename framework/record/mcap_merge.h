// Merging recordings: one MCAP file holding every channel and message of several, e.g. the
// recordings each process of a split run made of its own topics (`cohort launch --record`), or
// recordings taken on each robot of a team (`cohort merge`).
//
// Messages come out in log-time order; among equal times, in the order of the inputs, then of
// each file. A channel (by topic) found in several inputs becomes one channel when its schema
// and message encoding agree, and is an error otherwise. Metadata records are kept once per
// name, from the first input that has it; in "cohort.run" the per-process key "process" is
// dropped, since the merged file holds the whole run. A damaged input contributes every intact
// message (McapReader's recovery) and its problems are returned as warnings.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "framework/record/mcap_writer.h"

namespace cohort::record {

struct MergeSummary {
  std::uint64_t messages = 0;         ///< messages written
  std::size_t channels = 0;           ///< channels written
  std::vector<std::string> warnings;  ///< "FILE: what", for each problem an input had
};

/// Writes `output` from `inputs` (see the file comment) with the recorder's chunking and
/// compression. Throws RecordError naming the file when an input cannot be opened, when two
/// inputs disagree on a channel, or when writing fails.
MergeSummary merge_recordings(const std::vector<std::string>& inputs, const std::string& output);

}  // namespace cohort::record
