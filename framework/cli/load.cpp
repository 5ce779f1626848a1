#include "framework/cli/load.h"

#include <cstdio>
#include <iostream>

#include "framework/cli/plugins.h"
#include "framework/record/replay_source.h"
#include "framework/record/run_metadata.h"

namespace cohort {

namespace {
// opts with the binary's plugin host answering the graph's `plugins:` list.
LoadOptions with_plugins(LoadOptions opts) {
  PluginHost* host = plugin_host();
  if (host && !opts.load_plugin)
    opts.load_plugin = [host](const std::string& name, const std::string& graph_dir) {
      std::string error;
      const std::string path = PluginHost::resolve(name, graph_dir, error);
      return error.empty() ? host->load(path) : error;
    };
  return opts;
}
}  // namespace

std::optional<GraphSpec> load_or_report(const std::string& path, const Registry& reg,
                                        const LoadOptions& opts) {
  Diagnostics diag;
  auto spec = load_graph(path, reg, with_plugins(opts), diag);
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
  rc.channels = record::recorded_channels(reader);
  return rc;
}

std::optional<GraphSpec> recorded_graph(const record::McapReader& reader, const std::string& file,
                                        const Registry& reg, const std::vector<std::string>& sets,
                                        const char* command) {
  const record::Metadata* meta = reader.find_metadata(record::kRunMetadataName);
  if (!meta || !meta->entries.count("graph") || !meta->entries.count("seed")) {
    if (command)
      std::fprintf(
          stderr,
          "%s: error: %s has no '%s' metadata with the graph and seed (not recorded by cohort run?)\n",
          command, file.c_str(), record::kRunMetadataName);
    return std::nullopt;
  }
  LoadOptions opts;
  for (const auto& [k, v] : record::run_overrides(*meta)) opts.overrides.push_back(k + "=" + v);
  for (const auto& s : sets) opts.overrides.push_back(s);
  try {
    opts.seed = std::stoull(meta->entries.at("seed"));
  } catch (const std::exception&) {
    if (command)
      std::fprintf(stderr, "%s: error: %s: bad seed '%s' in the run metadata\n", command, file.c_str(),
                   meta->entries.at("seed").c_str());
    return std::nullopt;
  }
  const std::string plugin_error = load_recorded_plugins(meta->entries);
  if (!plugin_error.empty()) {
    if (command) std::fprintf(stderr, "%s: error: %s: %s\n", command, file.c_str(), plugin_error.c_str());
    return std::nullopt;
  }
  const std::string graph_path = meta->entries.count("graph_path") ? meta->entries.at("graph_path") : file;
  Diagnostics diag;
  auto spec = load_graph_text(meta->entries.at("graph"), graph_path, reg, with_plugins(opts), diag);
  if (!spec && command) {
    diag.print(std::cerr);
    std::fprintf(stderr, "%s: error: the recorded graph (%s) does not load\n", command, graph_path.c_str());
  }
  return spec;
}

}  // namespace cohort
