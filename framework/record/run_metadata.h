// The Metadata record that describes a recorded run, so a recording can be re-executed.
#pragma once

#include <cstdint>
#include <map>
#include <string>

#include "framework/record/mcap_records.h"

namespace cohort::record {

/// Name of the run's Metadata record.
inline constexpr const char* kRunMetadataName = "cohort.run";

/// A Metadata record "cohort.run" with entries: cohort_version, graph_path, graph (the graph
/// file's text), seed, and "override.<key>" = value for every command-line override.
Metadata run_metadata(const std::string& graph_path, const std::string& graph_text, std::uint64_t seed,
                      const std::map<std::string, std::string>& overrides = {});

/// The overrides stored by run_metadata() (keys without the "override." prefix).
std::map<std::string, std::string> run_overrides(const Metadata& m);

}  // namespace cohort::record
