// The paper's scenarios (section 3) in closed loop: plant, cameras, estimators and NMPFCs run from
// the graph files of graphs/paper/, and the outcomes the paper reports are asserted on the true
// poses: every robot ends at D_val = 1.2 +- 0.1 m from the ball facing it (5 degrees, 10 with
// vision noise), the three spread around it, no collision ever, the formation kept around a
// moving ball, and det Sigma_Merged lower at the end than at the start. Then the same with start
// jitter over several seeds.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "tests/world/scenario_run.h"

namespace cohort::world_test {
namespace {

const double kDeg = std::acos(-1.0) / 180;

struct Scenario {
  const char* name;
  const char* graph;
  bool noisy = false;       ///< vision noise: judged over the last seconds, 10 degrees
  double moving_from = -1;  ///< time the ball is set moving (kick or push) [s], -1: never
};

const double kMinGap = 90;  ///< smallest angular gap at the end [deg]

// Gap bounds: 90 degrees for every scenario, noisy or not, on the last frame (without noise) or
// the mean of the last two seconds (with noise), and 15 less at any instant of those seconds.
// What makes them hold: (18e) alone stops pushing two robots apart at D_M = 1.5 m, 77 degrees at
// D_val = 1.2 m, and (18a) cannot tell a robot from one opposite it (eq. 17 is symmetric under a
// half turn, so 0/60/120 degrees is as good as 0/120/240); cohort's spread term (the team's mean
// unit bearing, components/nmpfc/README.md) spreads them around the full circle. Before it, Real 2
// ended at 77-86 degrees on every seed. Sim 4 ends as the moving ball left it: P_val = 0, 0, 1 asks
// for a T (two robots beside the ball, one in front), 90, 90 and 180 degrees.
const Scenario kSim1{"sim1", "graphs/paper/sim1_convergence.yaml"};
const Scenario kSim2{"sim2", "graphs/paper/sim2_line_start.yaml"};
const Scenario kSim4{"sim4", "graphs/paper/sim4_keep_formation.yaml", false, 6.0};
const Scenario kReal1{"real1", "graphs/paper/real1_convergence.yaml", true, -1};
const Scenario kReal2{"real2", "graphs/paper/real2_line_start.yaml", true, -1};
const Scenario kReal4{"real4", "graphs/paper/real4_keep_formation.yaml", true, 8.0};

double mean_over(const metrics::Series& s, double from, double to) {
  double sum = 0;
  int n = 0;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (s.t[i] >= from && s.t[i] <= to) sum += s.v[i], ++n;
  return n ? sum / n : 0;
}

double mean_abs_over(const metrics::Series& s, double from, double to) {
  metrics::Series a = s;
  for (double& v : a.v) v = std::abs(v);
  return mean_over(a, from, to);
}

/// Asserts the paper's outcomes on one run.
void judge(const Scenario& sc, const Run& run, const std::string& label) {
  SCOPED_TRACE(label);
  ASSERT_GT(run.frames.size(), 50u) << "the run produced no frames";
  metrics::Settings settings;
  settings.facing_tolerance = (sc.noisy ? 10.0 : 5.0) * kDeg;
  const metrics::TeamSeries ts = metrics::evaluate(run.frames, settings);
  const metrics::Summary sum = metrics::summarize(ts, settings);
  const metrics::Frame& last = run.frames.back();

  // No collision ever, robots with one another, with the ball or with the walls.
  EXPECT_EQ(run.collisions_total, 0u);
  const metrics::CollisionCount cc = metrics::count_collisions(run.contacts);
  EXPECT_EQ(cc.robot_robot, 0u) << "first at t = " << cc.first.value_or(-1);

  // The end: at D_val, facing the ball, spread around it. Without noise, the last frame. With
  // noise the estimate, and so the formation, keeps moving a little: the mean over the last two
  // seconds must be within the bounds, every frame of them within twice the bounds.
  const double window = sc.noisy ? 2.0 : 0.0;
  const double facing_tol = (sc.noisy ? 10.0 : 5.0) * kDeg;
  for (const auto& r : ts.robots) {
    const auto d = metrics::range(r.distance, last.t - window, last.t);
    const auto f = metrics::range(r.facing_error, last.t - window, last.t);
    ASSERT_TRUE(d && f);
    const double d_mean = mean_over(r.distance, last.t - window, last.t);
    const double f_mean = mean_abs_over(r.facing_error, last.t - window, last.t);
    EXPECT_NEAR(d_mean, 1.2, 0.1) << "robot " << r.id;
    EXPECT_LE(f_mean, facing_tol) << "robot " << r.id;
    if (sc.noisy) {
      EXPECT_NEAR(d->min, 1.2, 0.2) << "robot " << r.id;
      EXPECT_NEAR(d->max, 1.2, 0.2) << "robot " << r.id;
      EXPECT_LE(std::max(-f->min, f->max), 2 * facing_tol) << "robot " << r.id;
    }
  }
  const auto gap = metrics::range(ts.smallest_gap, last.t - window, last.t);
  ASSERT_TRUE(gap);
  const double gap_mean = mean_over(ts.smallest_gap, last.t - window, last.t);
  EXPECT_GE(gap_mean, kMinGap * kDeg) << "smallest angular gap " << gap_mean / kDeg << " deg";
  if (sc.noisy) {
    EXPECT_GE(gap->min, kMinGap * kDeg - 15 * kDeg) << "smallest angular gap " << gap->min / kDeg << " deg";
  }

  // The merged covariance of the team's view went down (the truth model, eq. 17 at the true
  // poses), and so did what the estimator merged from the observations it accepted.
  EXPECT_LT(sum.final_merged_det, sum.initial_merged_det);
  ASSERT_FALSE(run.observed_merged_det.empty());
  if (!sc.noisy) {
    EXPECT_LT(run.observed_merged_det.v.back(), run.observed_merged_det.v.front());
  }

  // Formation kept around the moving ball.
  if (sc.moving_from >= 0) {
    int moving = 0;
    for (const auto& f : run.frames) {
      if (f.t < sc.moving_from || std::hypot(f.target_velocity.x, f.target_velocity.y) < 0.05) continue;
      ++moving;
      for (const auto& r : f.robots) {
        const double d = metrics::distance(r.pose, f.target);
        EXPECT_NEAR(d, 1.2, 0.3) << "robot " << r.id << " at t = " << f.t;
      }
    }
    EXPECT_GT(moving, 10) << "the ball hardly moved";
  }

  std::printf(
      "[%s] %.0f s in %.2f s wall; converged at %s s; final gap %.0f deg; det Sigma_Merged %.3g -> %.3g; "
      "min pair distance %.2f m\n",
      label.c_str(), run.sim_s, run.wall_s,
      sum.team_convergence_time ? std::to_string(*sum.team_convergence_time).substr(0, 5).c_str() : "never",
      sum.final_smallest_gap / kDeg, sum.initial_merged_det, sum.final_merged_det, sum.min_pair_distance);
}

void run_and_judge(const Scenario& sc) {
  RunSpec spec;
  spec.graph = sc.graph;
  judge(sc, run_scenario(spec), sc.name);
}

TEST(PaperScenario, Sim1Convergence) {
  run_and_judge(kSim1);
}
TEST(PaperScenario, Sim2LineStart) {
  run_and_judge(kSim2);
}
TEST(PaperScenario, Sim4KeepFormation) {
  run_and_judge(kSim4);
}
TEST(PaperScenario, Real1Convergence) {
  run_and_judge(kReal1);
}
TEST(PaperScenario, Real2LineStart) {
  run_and_judge(kReal2);
}
TEST(PaperScenario, Real4KeepFormation) {
  run_and_judge(kReal4);
}

TEST(PaperScenario, SameSeedSameRunOtherSeedOtherNoise) {
  RunSpec spec;
  spec.graph = kReal1.graph;
  spec.overrides = {"clock.duration=5"};
  const world_test::Run a = run_scenario(spec), b = run_scenario(spec);
  spec.seed = 2;
  const world_test::Run c = run_scenario(spec);
  ASSERT_FALSE(a.frames.empty());
  ASSERT_EQ(a.frames.size(), b.frames.size());
  const auto& fa = a.frames.back().robots;
  const auto& fb = b.frames.back().robots;
  const auto& fc = c.frames.back().robots;
  for (std::size_t i = 0; i < fa.size(); ++i) {
    EXPECT_EQ(fa[i].pose.x, fb[i].pose.x);
    EXPECT_EQ(fa[i].pose.theta, fb[i].pose.theta);
    EXPECT_NE(fa[i].pose.x, fc[i].pose.x);  // the cameras' noise follows the graph seed
  }
}

// --- start jitter over seeds --------------------------------------------------------------------

struct Start {
  const Scenario* sc;
  std::vector<metrics::RobotSample> robots;  ///< the paper's start poses
};

const Start kStarts[] = {
    {&kSim1, {{1, {3.5, -1.8, 0}}, {2, {-3.5, -1.8, 0}}, {3, {0.0, 3.5, 0}}}},
    {&kSim2, {{1, {-5.5, 0, 0}}, {2, {-4.5, 0, 0}}, {3, {-3.5, 0, 0}}}},
    {&kSim4, {{1, {0, -1.5, 0}}, {2, {0, 1.5, 0}}, {3, {1.5, 0, 0}}}},
    {&kReal1, {{1, {-3, 1.7, 270 * kDeg}}, {2, {0, -2, 270 * kDeg}}, {3, {3, 1.7, 270 * kDeg}}}},
    {&kReal2, {{1, {2, 0, 0}}, {2, {3, 0, 0}}, {3, {4, 0, 0}}}},
    {&kReal4, {{1, {0, 1.5, 0}}, {2, {0, -1.5, 0}}, {3, {-1.5, 0, 0}}}},
};

class Jittered : public ::testing::TestWithParam<std::tuple<int, int>> {};

TEST_P(Jittered, SameOutcomes) {
  const auto [which, seed] = GetParam();
  const Start& st = kStarts[which];
  const std::vector<metrics::RobotSample> robots = jittered_start(st.robots, which, seed);
  RunSpec spec;
  spec.graph = st.sc->graph;
  spec.seed = static_cast<std::uint64_t>(seed);
  spec.overrides = {robots_override(robots)};
  judge(*st.sc, run_scenario(spec), std::string(st.sc->name) + " jitter seed " + std::to_string(seed));
}

INSTANTIATE_TEST_SUITE_P(PaperScenario, Jittered,
                         ::testing::Combine(::testing::Range(0, 6), ::testing::Range(1, 4)),
                         [](const ::testing::TestParamInfo<std::tuple<int, int>>& i) {
                           return std::string(kStarts[std::get<0>(i.param)].sc->name) + "_seed" +
                                  std::to_string(std::get<1>(i.param));
                         });

}  // namespace
}  // namespace cohort::world_test
