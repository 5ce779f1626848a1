#include "tests/world/rest_outcome.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace cohort::world_test {
namespace {

const double kDeg = std::acos(-1.0) / 180;
constexpr double kWindow = 2.0;  // the last seconds judged [s]
constexpr double kDVal = 1.2;    // [m]

double mean_abs_over(const metrics::Series& s, double from, double to) {
  double sum = 0;
  int n = 0;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (s.t[i] >= from && s.t[i] <= to) sum += std::abs(s.v[i]), ++n;
  return n ? sum / n : 0;
}

double max_abs_over(const metrics::Series& s, double from, double to, double offset) {
  double m = 0;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (s.t[i] >= from && s.t[i] <= to) m = std::max(m, std::abs(s.v[i] - offset));
  return m;
}

}  // namespace

const std::vector<RestCase>& rest_cases() {
  static const std::vector<RestCase> cases = {
      {"real1",
       "graphs/paper/real1_convergence.yaml",
       {{1, {-3, 1.7, 270 * kDeg}}, {2, {0, -2, 270 * kDeg}}, {3, {3, 1.7, 270 * kDeg}}},
       3},
      {"real2", "graphs/paper/real2_line_start.yaml", {{1, {2, 0, 0}}, {2, {3, 0, 0}}, {3, {4, 0, 0}}}, 4},
      {"real4",
       "graphs/paper/real4_keep_formation.yaml",
       {{1, {0, 1.5, 0}}, {2, {0, -1.5, 0}}, {3, {-1.5, 0, 0}}},
       5},
      {"team5_noisy",
       "graphs/examples/team5_noisy.yaml",
       {{1, {-4.5, -2.5, 0.0}},
        {2, {-4.0, 2.0, -0.5}},
        {3, {0.0, 3.0, -1.57}},
        {4, {4.0, 1.5, 3.14}},
        {5, {3.0, -2.8, 2.0}}},
       6},
  };
  return cases;
}

Run run_rest_case(const RestCase& c, int seed) {
  RunSpec spec;
  spec.graph = c.graph;
  if (seed > 0) {
    spec.seed = static_cast<std::uint64_t>(seed);
    spec.overrides = {robots_override(jittered_start(c.start, c.jitter_index, seed))};
  }
  return run_scenario(spec);
}

RestOutcome judge_rest(const Run& run) {
  RestOutcome o;
  o.contacts = run.collisions_total;
  if (run.frames.empty()) return o;
  const metrics::Settings settings;
  const metrics::TeamSeries ts = metrics::evaluate(run.frames, settings);
  const double to = run.frames.back().t, from = to - kWindow;
  o.speed = metrics::mean_speed(run.frames, from, to);
  for (const auto& r : ts.robots) {
    o.worst_distance = std::max(o.worst_distance, max_abs_over(r.distance, from, to, kDVal));
    o.worst_facing = std::max(o.worst_facing, mean_abs_over(r.facing_error, from, to));
    o.worst_facing_any = std::max(o.worst_facing_any, max_abs_over(r.facing_error, from, to, 0));
  }
  return o;
}

std::string rest_failures(const RestOutcome& o) {
  std::string f;
  auto add = [&f](const std::string& s) { f += (f.empty() ? "" : ", ") + s; };
  char b[96];
  if (o.contacts > 0) add(std::to_string(o.contacts) + " contacts");
  if (o.speed >= 0.05) std::snprintf(b, sizeof b, "moving at %.3f m/s", o.speed), add(b);
  if (o.worst_distance > 0.1) std::snprintf(b, sizeof b, "%.2f m off the ring", o.worst_distance), add(b);
  if (o.worst_facing > 5 * kDeg)
    std::snprintf(b, sizeof b, "facing %.1f deg off", o.worst_facing / kDeg), add(b);
  return f;
}

}  // namespace cohort::world_test
