// The recording's uses: CSV export and replay into a graph.
#include "fuzz/mcap_uses.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

#include "components/all_components.h"
#include "framework/exec/executor.h"
#include "framework/graph/loader.h"
#include "framework/record/replay_source.h"
#include "fuzz/entries.h"
#include "tools/report/csv_export.h"
#include "tools/report/known_types.h"

namespace cohort::fuzz {
namespace {

std::FILE* null_stream() {
  static std::FILE* null = std::fopen("/dev/null", "w");
  return null;
}

const std::string& scratch_dir() {
  static const std::string d =
      (std::filesystem::temp_directory_path() / ("cohort_fuzz_csv_" + std::to_string(::getpid()))).string();
  return d;
}

// The downstream of graphs/examples/replay_estimators.yaml, one robot, on a coarse clock so that a
// half second is 50 ticks.
const char* const kReplayGraph = R"(
clock: {mode: simulated, step: 0.01, seed: 1}
external: [plant.states, vision_1.observation, vision_2.observation, vision_3.observation]
components:
  - {name: estimator_1, type: estimator, rate: 25, params: {id: 1, mode: fused}}
connections:
  - {from: vision_1.observation, to: estimator_1.own}
  - {from: vision_2.observation, to: estimator_1.mates}
  - {from: vision_3.observation, to: estimator_1.mates}
  - {from: plant.states, to: estimator_1.team}
)";

/// The replay graph validated against the recording's channels, as `cohort replay --graph` loads
/// it (framework/cli/load.h, channels_of); nullopt when the recording cannot feed it.
std::optional<GraphSpec> replay_graph(const record::McapReader& reader) {
  LoadOptions o;
  o.external.emplace();
  o.external->name = "the recording fuzz.mcap";
  o.external->channels = record::recorded_channels(reader);
  Diagnostics diag;
  auto spec = load_graph_text(kReplayGraph, COHORT_SOURCE_DIR "/graphs/fuzz_replay.yaml",
                              built_in_components(), o, diag);
  for (const Diagnostic& d : diag.items()) check(!d.loc.file.empty(), "an error without its file");
  return spec;
}

/// The end of the replayed window in graph time [ns]: the recording's last message, at most 0.5 s.
std::int64_t window_end(const record::McapReader& reader, std::uint64_t origin) {
  const std::uint64_t last = reader.statistics().message_end_time;
  const std::uint64_t span = last >= origin ? last - origin : 0;
  return static_cast<std::int64_t>(std::min<std::uint64_t>(span, 500'000'000));
}

}  // namespace

void export_recording(record::McapReader& reader, const std::map<std::uint16_t, std::uint64_t>& per_channel) {
  report::ExportResult result;
  std::string error;
  if (report::export_csv(reader, report::registered_types(), scratch_dir(), result, error, false,
                         null_stream())) {
    std::uint64_t exported = 0, counted = 0;
    for (const auto& f : result.files) {
      check(std::filesystem::path(f.path).parent_path() == scratch_dir(), "a CSV file outside its directory");
      exported += f.rows + f.undecodable;
    }
    for (const auto& [id, n] : per_channel) counted += reader.channels().count(id) ? n : 0;
    check(exported == counted, "the CSV export lost or invented messages");
  }
  std::error_code ec;
  std::filesystem::remove_all(scratch_dir(), ec);  // nothing left behind, input after input
}

void replay_recording(record::McapReader& reader) {
  const auto spec = replay_graph(reader);
  if (!spec) return;
  Executor ex(*spec, built_in_components());
  const std::uint64_t origin = record::time_origin(reader);
  record::ReplaySource source(reader, origin);
  for (Inlet* in : ex.inlets()) source.feed(*in);
  if (source.fed().empty()) return;
  ex.add_source(source);
  const std::int64_t end = window_end(reader, origin);
  ex.start_at(0);
  source.start(0, end);
  RunOptions ro;
  ro.end_ns = end;
  bool sought = false;
  ro.gate = [&](double&) {
    GateAction a;
    if (!sought && ex.now_ns() >= end / 2) {
      sought = true;
      a.seek_ns = 0;
    }
    return a;
  };
  try {
    (void)ex.run(ro);
  } catch (const std::runtime_error&) {
  }
}

}  // namespace cohort::fuzz
