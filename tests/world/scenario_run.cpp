#include "tests/world/scenario_run.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "components/msgs/merged.h"
#include "components/msgs/robot.h"
#include "components/msgs/target.h"
#include "components/msgs/world.h"
#include "framework/exec/executor.h"
#include "framework/graph/loader.h"
#include "tests/support/graph_run.h"

namespace cohort::world_test {

namespace {
/// The graph of spec.text, read as the file spec.graph; fails the current test when it does not load.
std::optional<GraphSpec> load_text(const RunSpec& spec) {
  LoadOptions opts;
  opts.overrides = spec.overrides;
  opts.seed = spec.seed;
  Diagnostics diag;
  auto g = load_graph_text(spec.text, std::string(COHORT_SOURCE_DIR) + "/" + spec.graph,
                           testing::all_components(), opts, diag);
  if (!g) {
    std::string all;
    for (const auto& e : diag.items()) all += e.str() + "\n";
    ADD_FAILURE() << "cannot load the graph text of " << spec.graph << ":\n" << all << spec.text;
  }
  return g;
}
}  // namespace

Run run_scenario(const RunSpec& spec) {
  Run run;
  auto g =
      spec.text.empty() ? testing::load_test_graph(spec.graph, spec.overrides, spec.seed) : load_text(spec);
  if (!g) return run;
  Executor ex(*g, testing::all_components());
  const int states = ex.find_topic("plant.states");
  const int ball = ex.find_topic("plant.ball");
  const int collisions = ex.find_topic("plant.collisions");
  const int merged = ex.find_topic("estimator_1.merged");
  if (states < 0 || ball < 0 || collisions < 0) {
    ADD_FAILURE() << spec.graph << " has no plant.states, plant.ball or plant.collisions";
    return run;
  }
  const auto frame_ns = static_cast<std::int64_t>(spec.frame_period * 1e9 + 0.5);
  const Slot* ball_slot = ex.topics()[ball].slot;
  ex.subscribe(states, [&](const Topic&, const Slot& s) {
    if (s.stamp_ns % frame_ns != 0) return;
    const auto& team = *static_cast<const msgs::TeamStates*>(s.data);
    const auto& b = *static_cast<const msgs::BallTruth*>(ball_slot->data);
    metrics::Frame f;
    f.t = static_cast<double>(s.stamp_ns) * 1e-9;
    for (const auto& r : team.robots) f.robots.push_back({r.id, {r.pose.x, r.pose.y, r.pose.theta}});
    // The tap runs after the plant's step, which wrote the ball too: it is as current.
    f.target_present = b.present;
    f.target = {b.position.x, b.position.y};
    f.target_velocity = {b.velocity.x, b.velocity.y};
    run.frames.push_back(f);
  });
  testing::ContactLog contacts;
  ex.subscribe(collisions, [&](const Topic&, const Slot& s) {
    contacts.add(*static_cast<const msgs::CollisionLog*>(s.data));
  });
  if (merged >= 0)
    ex.subscribe(merged, [&](const Topic&, const Slot& s) {
      const auto& m = *static_cast<const msgs::MergedCovariance*>(s.data);
      if (m.observers > 0) run.observed_merged_det.add(m.stamp, m.det);
    });
  const RunResult r = ex.run({});
  run.contacts = contacts.contacts();
  run.collisions_total = contacts.total();
  run.sim_s = r.sim_s;
  run.wall_s = r.wall_s;
  return run;
}

std::vector<metrics::RobotSample> jittered_start(std::vector<metrics::RobotSample> robots, int scenario,
                                                 int seed) {
  std::mt19937_64 rng(static_cast<std::uint64_t>(1000 * scenario + seed));
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (auto& r : robots) {
    r.pose.x += 0.15 * u(rng);
    r.pose.y += 0.15 * u(rng);
    r.pose.theta += 0.3 * u(rng);
  }
  return robots;
}

std::string robots_override(const std::vector<metrics::RobotSample>& robots) {
  std::string s = "plant.robots=[";
  char buf[128];
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const auto& r = robots[i];
    std::snprintf(buf, sizeof buf, "%s[%d, %.6f, %.6f, %.6f]", i ? ", " : "", r.id, r.pose.x, r.pose.y,
                  r.pose.theta);
    s += buf;
  }
  return s + "]";
}

}  // namespace cohort::world_test
