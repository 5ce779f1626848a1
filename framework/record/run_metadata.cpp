#include "framework/record/run_metadata.h"

#include "framework/record/mcap_writer.h"

namespace cohort::record {
namespace {
constexpr const char* kOverridePrefix = "override.";
}

Metadata run_metadata(const std::string& graph_path, const std::string& graph_text, std::uint64_t seed,
                      const std::map<std::string, std::string>& overrides) {
  Metadata m;
  m.name = kRunMetadataName;
  m.entries["cohort_version"] = cohort_version();
  m.entries["graph_path"] = graph_path;
  m.entries["graph"] = graph_text;
  m.entries["seed"] = std::to_string(seed);
  for (const auto& [k, v] : overrides) m.entries[kOverridePrefix + k] = v;
  return m;
}

std::map<std::string, std::string> run_overrides(const Metadata& m) {
  std::map<std::string, std::string> out;
  const std::string prefix = kOverridePrefix;
  for (const auto& [k, v] : m.entries)
    if (k.compare(0, prefix.size(), prefix) == 0) out[k.substr(prefix.size())] = v;
  return out;
}

}  // namespace cohort::record
