// The live graph channel's message (its schema: graph_schema.h): built on the server thread from
// what does not change (GraphInfo), the loop's latest snapshot and the run control's state.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "framework/live/graph_info.h"
#include "framework/live/run_control.h"
#include "framework/live/run_snapshot.h"

namespace cohort::live {

/// A topic is stale when nothing was published on it for this many of its intervals: its
/// producer's period, or its own mean interval so far when that is longer (a plant publishes its
/// obstacles once a second, a mode switch its events when they happen).
inline constexpr int kStalePeriods = 3;

struct GraphMessageParts {
  const GraphInfo* graph = nullptr;
  const RunSnapshot* snapshot = nullptr;
  RunControl::State state;
  const std::vector<std::uint64_t>* client_dropped = nullptr;  ///< by topic index; may be null
  /// A replay's seekable range [start, end] [ns]; unset for a run.
  std::optional<std::pair<std::int64_t, std::int64_t>> replay;
};

/// The message's JSON text.
std::string graph_message_json(const GraphMessageParts& parts);

/// Whether a topic last published at last_ns (-1: never) after `count` publishes since start_ns is
/// stale at now_ns, its producer stepping every period_ns (0: unknown, never stale) [ns].
bool stale(std::int64_t last_ns, std::uint64_t count, std::int64_t now_ns, std::int64_t period_ns,
           std::int64_t start_ns);

}  // namespace cohort::live
