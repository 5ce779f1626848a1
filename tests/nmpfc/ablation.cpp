// nmpfc_ablation: the evidence table of components/nmpfc/README.md. Runs the kinematic closed
// loop (closed_loop.h) for cohort's defaults and for each decision undone, on the paper's
// layouts, and prints one row per variant. Not a test: it asserts nothing.
//
//   build/tests/nmpfc/nmpfc_ablation [seeds]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

#include "tests/nmpfc/closed_loop.h"

using namespace cohort::nmpfc;
using namespace cohort::nmpfc::test;

namespace {

struct Variant {
  const char* name;
  std::function<void(Config&)> change;
};

struct LineStats {
  int runs = 0, collided = 0, converged = 0;
  double slowest = 0, closest = 1e9;
  double gap = 360;  ///< smallest final angular gap around the ball over the runs [deg]
};

/// The smallest angular gap between the robots around the target at the origin [deg].
double smallest_gap(const LoopResult& r) {
  std::vector<double> a;
  for (const Pose& p : r.final_pose) a.push_back(std::atan2(p.y, p.x));
  std::sort(a.begin(), a.end());
  double g = 360;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double next = i + 1 < a.size() ? a[i + 1] : a[0] + 2 * kPi;
    g = std::min(g, (next - a[i]) * 180 / kPi);
  }
  return g;
}

LineStats lines(const Config& c, const std::vector<Pose>& start, double v_max, int seeds) {
  LineStats st;
  for (int seed = -1; seed < seeds; ++seed) {
    LoopSetup s;
    s.config = c;
    s.config.limits.v_max = v_max;
    s.start = seed < 0 ? start : jittered(start, 0.05, static_cast<unsigned>(seed));
    const LoopResult r = run_loop(s);
    ++st.runs;
    st.collided += r.collisions > 0;
    const bool ok = r.converged_at >= 0 && r.converged_at <= 20;
    st.converged += ok;
    st.slowest = std::max(st.slowest, ok ? r.converged_at : 99.0);
    st.closest = std::min(st.closest, r.min_separation);
    st.gap = std::min(st.gap, smallest_gap(r));
  }
  return st;
}

double converged(const Config& c, const std::vector<Pose>& start, double v_max) {
  LoopSetup s;
  s.config = c;
  s.config.limits.v_max = v_max;
  s.start = start;
  const LoopResult r = run_loop(s);
  return r.collisions > 0 ? -2 : r.converged_at;
}

}  // namespace

int main(int argc, char** argv) {
  const int seeds = argc > 1 ? std::atoi(argv[1]) : 20;
  const std::vector<Variant> variants = {
      {"cohort defaults", [](Config&) {}},
      {"20 iterations (paper)", [](Config& c) { c.rprop.iterations = 20; }},
      {"body coordinates", [](Config& c) { c.coordinates = Coordinates::Body; }},
      {"body coordinates, 20 it",
       [](Config& c) { c.coordinates = Coordinates::Body, c.rprop.iterations = 20; }},
      {"shrink all on reject", [](Config& c) { c.rprop.shrink_all_on_reject = true; }},
      {"no close zone", [](Config& c) { c.cost.w.close = 0; }},
      {"no symmetry rule", [](Config& c) { c.symmetry_break = false; }},
      {"no rest term", [](Config& c) { c.cost.w.rest = 0; }},
      {"lambda_a = 0", [](Config& c) { c.cost.w.a = 0; }},
      {"lambda_a = 100", [](Config& c) { c.cost.w.a = 100; }},
      {"lambda_a = 1000", [](Config& c) { c.cost.w.a = 1000; }},
      {"(18a) at the ranges", [](Config& c) { c.cost.uncertainty = Uncertainty::Ranges; }},
      {"(18a) at the ranges, 100",
       [](Config& c) { c.cost.uncertainty = Uncertainty::Ranges, c.cost.w.a = 100; }},
      {"(18a) on the bearings", [](Config& c) { c.cost.uncertainty = Uncertainty::Bearings; }},
      {"no spread term", [](Config& c) { c.cost.w.spread = 0; }},
      {"spread 100", [](Config& c) { c.cost.w.spread = 100; }},
      {"spread 1000", [](Config& c) { c.cost.w.spread = 1000; }},
      {"previous (ranges, 100, -)",
       [](Config& c) { c.cost.uncertainty = Uncertainty::Ranges, c.cost.w.a = 100, c.cost.w.spread = 0; }},
      {"(18c) with theta(k)", [](Config& c) { c.cost.facing = Facing::Current; }},
      {"(18e) as printed", [](Config& c) { c.cost.proximity = Proximity::Literal; }},
      {"smoothing 1e-3", [](Config& c) { c.cost.smoothing = 1e-3; }},
      {"paper as printed",
       [](Config& c) {
         c.rprop.iterations = 20;
         c.coordinates = Coordinates::Body;
         c.rprop.shrink_all_on_reject = true;
         c.cost.w.close = 0;
         c.symmetry_break = false;
         c.cost.w.rest = 0;
         c.cost.facing = Facing::Current;
         c.cost.proximity = Proximity::Literal;
         c.cost.uncertainty = Uncertainty::Ranges;
         c.cost.w.spread = 0;
       }},
  };
  std::printf(
      "Sim 1 / Real 1: time [s] until every robot stays at 1.2 +- 0.1 m, facing <= 5 deg, < 0.05 m/s\n");
  std::printf("  (-1 never, -2 collided). Lines: exact start + %d seeds of 5 cm / 0.05 rad jitter:\n", seeds);
  std::printf(
      "  runs with a collision (centres < 0.5 m), runs converged by 20 s, slowest, closest pair, smallest\n"
      "  final angular gap around the ball over the runs [deg].\n");
  std::printf(
      "Lone: final distance of one robot [m]. Pair: final angle between two robots arriving together.\n\n");
  std::printf("%-26s %6s %6s | %-30s | %-30s | %6s %6s\n", "variant", "Sim1", "Real1",
              "Sim 2: coll conv slow min gap", "Real 2: coll conv slow min gap", "lone", "pair");
  for (const Variant& v : variants) {
    Config c;
    v.change(c);
    const LineStats s2 = lines(c, sim2_start(), 1.5, seeds);
    const LineStats r2 = lines(c, real2_start(), 0.7, seeds);
    LoopSetup lone;
    lone.config = c;
    lone.start = {{-4, 0, 0}};
    const double lone_d = run_loop(lone).final_distance[0];
    LoopSetup pair;
    pair.config = c;
    pair.start = {{-4, 0.4, 0}, {-4, -0.4, 0}};
    const LoopResult pr = run_loop(pair);
    const double gap = std::fabs(angle_diff(std::atan2(pr.final_pose[0].y, pr.final_pose[0].x),
                                            std::atan2(pr.final_pose[1].y, pr.final_pose[1].x))) *
                       180 / kPi;
    std::printf("%-26s %6.1f %6.1f | %4d %4d %6.1f %6.2f %5.1f | %4d %4d %6.1f %6.2f %5.1f | %6.3f %6.1f\n",
                v.name, converged(c, sim1_start(), 1.5), converged(c, real1_start(), 0.7), s2.collided,
                s2.converged, s2.slowest, s2.closest, s2.gap, r2.collided, r2.converged, r2.slowest,
                r2.closest, r2.gap, lone_d, gap);
  }
  return 0;
}
