#include "framework/cli/load.h"

#include <iostream>

namespace cohort {

std::optional<GraphSpec> load_or_report(const std::string& path, const Registry& reg,
                                        const LoadOptions& opts) {
  Diagnostics diag;
  auto spec = load_graph(path, reg, opts, diag);
  if (!diag.ok()) {
    diag.print(std::cerr);
    std::cerr << path << ": " << diag.size() << (diag.size() == 1 ? " error" : " errors") << "\n";
  }
  return spec;
}

ExternalChannels channels_of(const record::McapReader& reader, const std::string& file) {
  ExternalChannels rc;
  rc.name = "the recording " + file;
  rc.listing = "`cohort info " + file + "` lists its channels";
  for (const auto& [id, ch] : reader.channels()) {
    auto s = reader.schemas().find(ch.schema_id);
    rc.channels.emplace_back(ch.topic, s != reader.schemas().end() ? s->second.name : std::string());
  }
  return rc;
}

}  // namespace cohort
