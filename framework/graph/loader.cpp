#include "framework/graph/loader.h"

#include <filesystem>

#include "framework/graph/raw_graph.h"

namespace cohort {

namespace {
// Loads the libraries of the `plugins:` list before validation, which needs their types; an
// error is reported at the entry that names the library. False when any failed.
bool load_plugins(const RawGraph& raw, const LoadOptions& options, Diagnostics& diag) {
  if (raw.plugins.kind == YamlNode::Null) return true;
  if (!raw.plugins.is_seq()) {
    diag.error(raw.plugins.loc, std::string("'plugins' must be a list of component libraries; found ") +
                                    raw.plugins.kind_name());
    return false;
  }
  const std::size_t before = diag.size();
  const std::string dir = std::filesystem::path(raw.file).parent_path().string();
  for (const YamlNode& item : raw.plugins.items) {
    if (!item.is_scalar() || item.text.empty()) {
      diag.error(item.loc, "a 'plugins' entry is the path or name of a component library");
    } else if (!options.load_plugin) {
      diag.error(item.loc, "this program does not load component libraries (the cohort binary does)");
    } else {
      const std::string error = options.load_plugin(item.text, dir.empty() ? "." : dir);
      if (!error.empty()) diag.error(item.loc, error);
    }
  }
  return diag.size() == before;
}

std::optional<GraphSpec> finish(const RawGraph& raw, const Registry& registry, const LoadOptions& options,
                                Diagnostics& diag) {
  // Unknown types would only repeat that their library did not load.
  if (!load_plugins(raw, options, diag)) return std::nullopt;
  GraphSpec spec;
  // Validation goes on after structural errors, so that one run reports all it can.
  validate_graph(raw, registry, options.overrides, options.external ? &*options.external : nullptr, spec,
                 diag);
  if (options.duration_s) spec.clock.duration_s = *options.duration_s;
  if (options.seed) spec.clock.seed = *options.seed;
  if (!diag.ok()) return std::nullopt;
  return spec;
}
}  // namespace

std::optional<GraphSpec> load_graph(const std::string& path, const Registry& registry,
                                    const LoadOptions& options, Diagnostics& diag) {
  RawGraph raw;
  read_raw_graph(path, nullptr, raw, diag);
  if (raw.files.empty()) return std::nullopt;  // nothing could be read at all
  return finish(raw, registry, options, diag);
}

std::optional<GraphSpec> load_graph_text(const std::string& text, const std::string& file,
                                         const Registry& registry, const LoadOptions& options,
                                         Diagnostics& diag) {
  RawGraph raw;
  read_raw_graph(file, &text, raw, diag);
  if (raw.files.empty()) return std::nullopt;
  return finish(raw, registry, options, diag);
}

}  // namespace cohort
