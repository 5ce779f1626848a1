// cohort merge OUT.mcap IN.mcap...: one recording from several (framework/record/mcap_merge.h),
// e.g. the recordings each robot of a team made of its own topics.
#include <cstdio>
#include <memory>

#include "framework/cli/commands.h"
#include "framework/record/mcap_merge.h"

namespace cohort {
namespace {

struct MergeArgs {
  std::string out;
  std::vector<std::string> inputs;
  bool quiet = false;
};

int merge(const MergeArgs& a) {
  record::MergeSummary s;
  try {
    s = record::merge_recordings(a.inputs, a.out);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cohort merge: error: %s\n", e.what());
    return kBadInput;
  }
  for (const std::string& w : s.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
  if (!a.quiet)
    std::fprintf(stderr, "merged %zu recordings: %llu messages on %zu channels to %s\n", a.inputs.size(),
                 static_cast<unsigned long long>(s.messages), s.channels, a.out.c_str());
  return kOk;
}

}  // namespace

void add_merge_command(CLI::App& app, int& exit_code) {
  auto a = std::make_shared<MergeArgs>();
  CLI::App* cmd = app.add_subcommand(
      "merge", "Write one MCAP recording holding every channel and message of several (in log-time order)");
  cmd->add_option("out", a->out, "MCAP file to write")->required();
  cmd->add_option("inputs", a->inputs, "recordings to merge")->required()->check(CLI::ExistingFile);
  cmd->add_flag("--quiet,-q", a->quiet, "print nothing but errors and warnings");
  cmd->callback([a, &exit_code] { exit_code = merge(*a); });
}

}  // namespace cohort
