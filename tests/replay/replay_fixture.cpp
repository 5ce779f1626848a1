#include "tests/replay/replay_fixture.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "components/all_components.h"
#include "framework/cli/commands.h"
#include "framework/exec/executor.h"
#include "framework/graph/loader.h"
#include "framework/record/run_metadata.h"
#include "framework/record/run_recording.h"

namespace cohort::replay_testing {

std::map<std::string, std::uint64_t> record_graph(const std::string& graph, const std::string& out,
                                                  const std::vector<std::string>& sets, double duration_s,
                                                  const std::string& topics) {
  const Registry& reg = built_in_components();
  LoadOptions opts;
  opts.overrides = sets;
  std::map<std::string, std::string> overrides;
  for (const auto& s : sets) overrides[s.substr(0, s.find('='))] = s.substr(s.find('=') + 1);
  if (duration_s > 0) {
    opts.duration_s = duration_s;
    overrides["clock.duration"] = std::to_string(duration_s);
  }
  const std::string path =
      std::filesystem::path(graph).is_absolute() ? graph : std::string(COHORT_SOURCE_DIR) + "/" + graph;
  Diagnostics diag;
  auto spec = load_graph(path, reg, opts, diag);
  if (!spec) {
    std::ostringstream os;
    diag.print(os);
    throw std::runtime_error("cannot load " + path + ": " + os.str());
  }
  Executor ex(*spec, reg);
  record::RunRecording rec(
      out, record::run_metadata(spec->file, spec->source_text, spec->clock.seed, overrides), false);
  std::map<std::string, std::uint64_t> counts;
  const record::TopicFilter filter(topics);
  ex.subscribe(rec, [&](const Topic& t) { return filter.matches(t.name); });
  for (const Topic& t : ex.topics()) {
    if (!filter.matches(t.name)) continue;
    std::uint64_t* n = &counts[t.name];
    ex.subscribe(t.index, [n](const Topic&, const Slot&) { ++*n; });
  }
  ex.run(RunOptions{});
  if (!rec.finish(stderr, true)) throw std::runtime_error("cannot write " + out);
  return counts;
}

std::string scratch(const std::string& name) {
  return cohort::testing::scratch_path("replay", name);
}

CliResult run_cohort(const std::string& args) {
  return cohort::testing::run_cohort_in(COHORT_SOURCE_DIR, args);
}

}  // namespace cohort::replay_testing
