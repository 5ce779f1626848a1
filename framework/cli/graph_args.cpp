#include "framework/cli/graph_args.h"

namespace cohort {

void add_graph_options(CLI::App& cmd, GraphArgs& a) {
  cmd.add_option("graph", a.graph, "graph file (YAML)")->required();
  cmd.add_option("--set", a.sets,
                 "override a parameter: component.param=value (or clock.key=value); repeatable")
      ->allow_extra_args(false);
  cmd.add_option("--duration", a.duration, "simulated seconds to run (replaces clock.duration)")
      ->check(CLI::PositiveNumber);
  // CLI11's NonNegativeNumber would print the range up to the largest double.
  const CLI::Validator whole_from_zero(
      [](std::string& v) {
        return v.empty() || v[0] == '-' ? "a seed is a whole number from 0, not '" + v + "'" : std::string();
      },
      "INT >= 0");
  cmd.add_option("--seed", a.seed, "graph seed (replaces clock.seed)")->check(whole_from_zero);
}

LoadOptions load_options(const GraphArgs& a) {
  LoadOptions opts;
  opts.overrides = a.sets;
  if (a.duration > 0) opts.duration_s = a.duration;
  if (a.seed >= 0) opts.seed = static_cast<std::uint64_t>(a.seed);
  return opts;
}

}  // namespace cohort
