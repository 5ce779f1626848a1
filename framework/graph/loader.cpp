#include "framework/graph/loader.h"

#include "framework/graph/raw_graph.h"

namespace cohort {

namespace {
std::optional<GraphSpec> finish(const RawGraph& raw, const Registry& registry, const LoadOptions& options,
                                Diagnostics& diag) {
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
