// The graph entries: a graph file's text, and --set lines on a shipped graph.
#include <string>
#include <vector>

#include "components/all_components.h"
#include "framework/exec/executor.h"
#include "framework/graph/loader.h"
#include "fuzz/entries.h"

namespace cohort::fuzz {
namespace {

/// Every error names the file it is in.
void check_diagnostics(const Diagnostics& diag) {
  check(!diag.ok(), "a graph that did not load reports no error");
  for (const Diagnostic& d : diag.items()) check(!d.loc.file.empty(), "an error without its file");
}

/// A graph that loads is built as a run would build it: every component constructed from its
/// parameters. A component may refuse its parameters with an exception; that is an answer.
void build(const GraphSpec& spec) {
  try {
    Executor ex(spec, built_in_components());
  } catch (const std::exception&) {
  }
}

}  // namespace

void graph_text(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  Diagnostics diag;
  const auto spec =
      load_graph_text(text, COHORT_SOURCE_DIR "/graphs/fuzz.yaml", built_in_components(), {}, diag);
  if (!spec) return check_diagnostics(diag);
  build(*spec);
}

void graph_overrides(const std::uint8_t* data, std::size_t size) {
  LoadOptions o;
  std::string line;
  for (std::size_t i = 0; i <= size && o.overrides.size() < 4; ++i) {
    if (i == size || data[i] == '\n') {
      o.overrides.push_back(line);
      line.clear();
    } else {
      line.push_back(static_cast<char>(data[i]));
    }
  }
  Diagnostics diag;
  const auto spec =
      load_graph(COHORT_SOURCE_DIR "/graphs/paper/sim1_convergence.yaml", built_in_components(), o, diag);
  if (!spec) return check_diagnostics(diag);
  build(*spec);
}

}  // namespace cohort::fuzz
