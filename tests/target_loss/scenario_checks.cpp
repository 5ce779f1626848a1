#include "tests/target_loss/scenario_checks.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "components/leader_planner/search_pattern.h"

namespace cohort::target_loss_test {

using msgs::FormationMode;

/// How long a search may take, from the area and the leader's speed: every point of the field is
/// within a camera's range (3 m) of the lawnmower (lanes 2.2 m apart, 1.8 m from the edges), so one
/// whole pass sees all of it. A ball placed just behind the leader waits for the next pass: the
/// leader first reaches its pattern (at most the inset area's diagonal), ends the pass it is on and
/// makes one more, each at most the longer of the two lane directions. A quarter more for turns
/// and detours, and t_found to be sure.
double search_bound() {
  planner::LawnmowerSpec along;
  along.area = {{-6, -4}, {6, 4}};
  along.margin = {1.8, 1.8};
  along.spacing = 3.0;
  planner::LawnmowerSpec across = along;
  across.along_longer = false;
  const double pass = std::max(planner::lawnmower_length(along), planner::lawnmower_length(across));
  const double reach = std::hypot(12 - 2 * 1.8, 8 - 2 * 1.8);
  return kTFound + 1.25 * (reach + 2 * pass) / kLeaderSpeed;
}

double round_the_leader_time(double from, double to, double v_leader, double v_follower, double d_val) {
  // phi: the angle from straight behind (u.V~ = -cos phi); gaining moves phi up, t . V^ = +-sin phi.
  const double a = std::acos(std::clamp(-from, -1.0, 1.0)), b = std::acos(std::clamp(-to, -1.0, 1.0));
  const double sign = b > a ? 1.0 : -1.0, w2 = v_follower * v_follower - v_leader * v_leader;
  const int n = 2000;
  double t = 0;
  for (int k = 0; k < n; ++k) {
    const double phi = a + (b - a) * (k + 0.5) / n, along = v_leader * std::sin(phi);
    const double s = -sign * along + std::sqrt(along * along + w2);  // the relative speed
    t += d_val * std::fabs(b - a) / n / s;
  }
  return t;
}

void expect_no_collision(const ScenarioRun& run) {
  EXPECT_EQ(run.collisions_total, 0u);
  for (const auto& c : run.contacts) ADD_FAILURE() << "contact " << c.a << " / " << c.b << " at t = " << c.t;
}

/// The team leaves Track t_lost after the last sighting (within one mode-switch period), all
/// together, to the same leader. Returns the time of the switch.
double expect_search_on_time(const ScenarioRun& run, double after, std::int32_t leader) {
  double when = -1;
  for (std::int32_t id = 1; id <= 3; ++id) {
    const Switch* sw = nullptr;
    for (const auto& s : run.switches)
      if (s.robot == id && s.t >= after && s.from == FormationMode::Track && s.to == FormationMode::Follow) {
        sw = &s;
        break;
      }
    if (!sw) {
      ADD_FAILURE() << "robot " << id << " never switched to search after t = " << after;
      continue;
    }
    EXPECT_EQ(sw->reason, "target lost");
    EXPECT_EQ(sw->leader, leader);
    const auto seen = last_sighting(run, sw->t);
    if (!seen) {
      ADD_FAILURE() << "no sighting before the switch";
      continue;
    }
    EXPECT_GE(sw->t - *seen, kTLost - 1e-9) << "robot " << id << " left Track early";
    EXPECT_LE(sw->t - *seen, kTLost + run.mode_period + 1e-9)
        << "robot " << id << " switched " << sw->t - *seen << " s after the last sighting";
    if (when >= 0) {
      EXPECT_LE(std::fabs(sw->t - when), run.mode_period + 1e-9) << "the team did not switch together";
    }
    when = sw->t;
  }
  return when;
}

/// The first return to Track after `after`, all robots within one period of each other; -1 if none.
double found_at(const ScenarioRun& run, double after) {
  double when = -1;
  for (std::int32_t id = 1; id <= 3; ++id) {
    for (const auto& s : run.switches)
      if (s.robot == id && s.t >= after && s.to == FormationMode::Track) {
        EXPECT_EQ(s.reason, "target found");
        if (when >= 0) {
          EXPECT_LE(std::fabs(s.t - when), run.mode_period + 1e-9);
        }
        when = s.t;
        break;
      }
  }
  return when;
}

/// Followers on straight stretches of the leader in [from, to]: D_val +- 0.3 m, inner product of
/// (19c) within 0.3 of -P_val. Returns the number of samples judged.
int expect_formation(const ScenarioRun& run, std::int32_t leader, const std::vector<std::int32_t>& followers,
                     double from, double to) {
  const auto straight = straight_stretches(run, leader, from, to, kSettle);
  for (const Sample* s : straight) {
    const msgs::RobotState* l = s->find(leader);
    for (std::int32_t f : followers) {
      const msgs::RobotState* r = s->find(f);
      if (!r) {
        ADD_FAILURE() << "robot " << f << " missing at t = " << s->t;
        continue;
      }
      EXPECT_NEAR(distance(*r, *l), kDVal, 0.3) << "robot " << f << " at t = " << s->t;
      EXPECT_NEAR(follow_inner_product(*r, *l), -p_val_follow(f), 0.3) << "robot " << f << " at t = " << s->t;
    }
  }
  return static_cast<int>(straight.size());
}

/// The end of the run as Sim 1 ends: every robot D_val +- 0.1 m from the ball, facing it within
/// 5 degrees, the three spread at least 90 degrees apart around it.
void expect_converged(const ScenarioRun& run) {
  ASSERT_FALSE(run.samples.empty());
  const Sample& last = run.samples.back();
  ASSERT_TRUE(last.ball.present);
  const metrics::Point ball{last.ball.position.x, last.ball.position.y};
  std::vector<metrics::Pose> poses;
  for (const auto& r : last.robots) {
    const metrics::Pose p{r.pose.x, r.pose.y, r.pose.theta};
    poses.push_back(p);
    EXPECT_NEAR(metrics::distance(p, ball), kDVal, 0.1) << "robot " << r.id;
    EXPECT_LE(std::fabs(metrics::facing_error(p, ball)), 5 * kDeg) << "robot " << r.id;
  }
  EXPECT_GE(metrics::smallest_gap(poses, ball), 90 * kDeg);
}

void report(const char* name, const ScenarioRun& run, double lost, double found, int straight) {
  std::printf(
      "[%s] %.0f s in %.2f s wall: lost at %.2f s, found at %.2f s (bound %.1f s), %d straight samples\n",
      name, run.sim_s, run.wall_s, lost, found, search_bound(), straight);
}

}  // namespace cohort::target_loss_test
