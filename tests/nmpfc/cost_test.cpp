// Cost (18)/(19) term by term against hand-computed values, the terms that vanish, the angle
// wrap in delta, and the exact gradient against central differences.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "components/nmpfc/cost.h"
#include "components/nmpfc/scene.h"

using namespace cohort::nmpfc;

namespace {

// One predicted step, one move: p_1 = p_0 + T R(theta_1) (v, vn), so a zero command stays put.
Config one_step() {
  Config c;
  c.cost.np = 1;
  c.cost.n1 = 1;
  c.cost.nc = 1;
  c.cost.T = 0.1;
  return c;
}

Weights only(double Weights::*w, double value) {
  Weights z;
  z.a = z.l0 = z.l1 = z.l2 = z.l3 = z.l4 = z.l5 = z.rest = z.close = z.spread = z.side = 0;
  z.*w = value;
  return z;
}

Problem at_origin(double theta, Vec2 target, Vec2 target_velocity = Vec2::Zero()) {
  Problem p;
  p.pose = Pose{0, 0, theta};
  p.center = TargetState{target, target_velocity};
  return p;
}

double eval(const Config& c, const Problem& p, const Controls& u, Terms* t = nullptr) {
  Scene s;
  prepare(c, p, s);
  return cost(c.cost, s, u, t);
}

}  // namespace

TEST(NmpfcCost, EachTermOfEighteenAgainstHandValues) {
  Config c = one_step();  // Table 1 weights, lambda_a = 300, spread 300, rest 20, close 2000
  Problem p = at_origin(0.5, Vec2(2, 0));
  Terms t;
  const double total = eval(c, p, Controls::Zero(), &t);
  EXPECT_NEAR(t.distance, 505 * 0.8, 1e-9);  // (18b): |1.2 - 2|
  EXPECT_NEAR(t.facing, 918 * 0.5, 1e-9);    // (18c): |0.5 - atan2(0, 2)|
  // (18a): a lone robot, normalised by a lone robot at D_val: det ratio (2 / 1.2)^3.
  EXPECT_NEAR(t.covariance, 300 * std::pow(2 / 1.2, 3), 1e-9);
  EXPECT_EQ(t.spread, 0);    // no mates
  EXPECT_EQ(t.position, 0);  // static target
  EXPECT_EQ(t.mates, 0);
  EXPECT_EQ(t.obstacles, 0);
  EXPECT_EQ(t.effort, 0);
  EXPECT_EQ(t.rest, 0);
  EXPECT_NEAR(total, t.covariance + t.distance + t.facing, 1e-9);
}

TEST(NmpfcCost, EighteenAHoldsEquationSeventeenAtDvalInsideTheCircle) {
  // A lone robot, normalised by a lone robot at D_val = 1.2 m: the det ratio is (d / 1.2)^3 where
  // eq. 17 is taken at d.
  Config c = one_step();
  c.cost.w = only(&Weights::a, 300);
  struct Case {
    Uncertainty u;
    double target_at, ratio;
  };
  const Case cases[] = {
      {Uncertainty::Outside, 2.0, std::pow(2 / 1.2, 3)},  // beyond D_val: as printed
      {Uncertainty::Outside, 1.0, 1.0},                   // inside: held at D_val
      {Uncertainty::Ranges, 2.0, std::pow(2 / 1.2, 3)},
      {Uncertainty::Ranges, 1.0, std::pow(1 / 1.2, 3)},  // nearer sees better: pulls inwards
      {Uncertainty::Bearings, 2.0, 1.0},
      {Uncertainty::Bearings, 1.0, 1.0},
  };
  for (const Case& k : cases) {
    c.cost.uncertainty = k.u;
    Terms t;
    eval(c, at_origin(0, Vec2(k.target_at, 0)), Controls::Zero(), &t);
    EXPECT_NEAR(t.covariance, 300 * k.ratio, 1e-9) << static_cast<int>(k.u) << " at " << k.target_at;
  }
  // Inside D_val the Outside form does not change with the distance: no radial gradient.
  c.cost.uncertainty = Uncertainty::Outside;
  Scene s;
  prepare(c, at_origin(0, Vec2(1.0, 0)), s);
  Controls g;
  cost_and_gradient(c.cost, s, Controls::Zero(), g);
  EXPECT_NEAR(g[0], 0, 1e-12);  // v: along the line of sight
}

TEST(NmpfcCost, SpreadTermIsTheTeamsMeanBearingSquared) {
  // Target at (2, 0): the robot's bearing from it is (-1, 0); mates at bearings (0, 1) and
  // (1, 0): the sum is (0, 1), |sum|^2 / 3^2 = 1/9.
  Config c = one_step();
  c.cost.w = only(&Weights::spread, 900);
  Problem p = at_origin(0, Vec2(2, 0));
  p.n_mates = 2;
  p.mates[0] = Mate{Vec2(2, 2), Vec2::Zero()};
  p.mates[1] = Mate{Vec2(5, 0), Vec2::Zero()};
  Terms t;
  EXPECT_NEAR(eval(c, p, Controls::Zero(), &t), 100, 1e-9);
  EXPECT_NEAR(t.spread, 100, 1e-9);
  // Evenly spread (120 degrees), at any distance: zero.
  const double k = std::sqrt(3.0) / 2;
  p.mates[0].position = Vec2(2 + 0.5 * 1.5, 1.5 * k);
  p.mates[1].position = Vec2(2 + 0.5 * 3.0, -3.0 * k);
  EXPECT_NEAR(eval(c, p, Controls::Zero()), 0, 1e-9);
  // Two robots on one side: the gradient is across the line of sight only, towards the free
  // side. Mates at bearings (0, 1) twice: the robot should move to -y (vn < 0 at heading 0).
  p.mates[0].position = Vec2(2, 1.2);
  p.mates[1].position = Vec2(2, 3);
  Scene s;
  prepare(c, p, s);
  Controls g;
  cost_and_gradient(c.cost, s, Controls::Zero(), g);
  EXPECT_NEAR(g[0], 0, 1e-12);  // radial
  EXPECT_GT(g[1], 0);           // d cost / d vn > 0: moving to +y costs more
  // Around a moving target (18d) places the robots: the spread fades with the still_speed ramp,
  // 0 at moving_speed (0.3 m/s) and beyond, half at 0.2 m/s.
  p.mates[0].position = Vec2(2, 2);
  p.mates[1].position = Vec2(5, 0);
  p.center.velocity = Vec2(0, 0.3);
  EXPECT_EQ(eval(c, p, Controls::Zero()), 0);
  p.center.velocity = Vec2(0, 0.2);  // the target moves 2 cm in the step: |sum|^2 = 0.967
  EXPECT_NEAR(eval(c, p, Controls::Zero()), 0.5 * 100 * 0.967, 0.1);
  p.center.velocity = Vec2::Zero();
  // Follow mode has no spread term.
  p.mode = CostMode::Follow;
  EXPECT_EQ(eval(c, p, Controls::Zero()), 0);
}

TEST(NmpfcCost, PositionTermEighteenD) {
  Config c = one_step();
  c.cost.w = only(&Weights::l2, 297);
  // Target at (2, 0) moving +x at 1 m/s: u = (1, 0) from robot to target, V~ = (1, 0).
  const Problem p = at_origin(0, Vec2(2, 0), Vec2(1, 0));
  c.cost.p_val = 0;
  EXPECT_NEAR(eval(c, p, Controls::Zero()), 297 * 1.0, 1e-9);
  c.cost.p_val = -1;  // behind the ball: |-1 + 1| = 0
  EXPECT_NEAR(eval(c, p, Controls::Zero()), 0, 1e-9);
  c.cost.p_val = 1;
  EXPECT_NEAR(eval(c, p, Controls::Zero()), 297 * 2.0, 1e-9);
  // Between still_speed (0.1 m/s) and moving_speed (0.3 m/s) the weight ramps: 0.2 m/s -> 0.5;
  // below still_speed (estimate jitter of a resting ball) the term is off.
  c.cost.p_val = 0;
  EXPECT_NEAR(eval(c, at_origin(0, Vec2(2, 0), Vec2(0.2, 0)), Controls::Zero()), 297 * 0.5, 1e-9);
  EXPECT_EQ(eval(c, at_origin(0, Vec2(2, 0), Vec2(0.05, 0.05)), Controls::Zero()), 0);
}

TEST(NmpfcCost, FollowTermsNineteen) {
  Config c = one_step();
  Problem p = at_origin(0.5, Vec2(2, 0), Vec2(1, 0));  // the leader, moving +x
  p.mode = CostMode::Follow;
  Terms t;
  c.cost.p_val = 0;
  eval(c, p, Controls::Zero(), &t);
  // The leader moved to (2.1, 0) during the step.
  EXPECT_NEAR(t.distance, 505 * 0.9, 1e-9);  // (19a)
  EXPECT_NEAR(t.facing, 918 * 0.5, 1e-9);    // (19b): faces the leader
  // (19c) uses eq. 13, robot minus leader = (-1, 0): u . V~ = -1, so |0 - 1| = 1 ...
  EXPECT_NEAR(t.position, 297 * 1.0, 1e-9);
  EXPECT_EQ(t.covariance, 0);  // no (18a) when following
  // ... and P_val = 1 is met by a robot behind the leader (as here).
  c.cost.p_val = 1;
  eval(c, p, Controls::Zero(), &t);
  EXPECT_NEAR(t.position, 0, 1e-9);
}

// The way-round push (side.h), reported with (19c): -lambda_side D_val side (angle round the leader
// from where the robot is at k), weighted by the leader's speed like (19c).
TEST(NmpfcCost, WayRoundPushInFollowMode) {
  Config c = one_step();
  c.cost.w = only(&Weights::side, 250);
  // Straight behind a leader moving along +x; one step of 0.1 m/s for 0.1 s along +y (heading 0,
  // vn) takes the robot 0.01 m across while the leader moves 0.05 m on: seen from the leader that
  // is clockwise, from -x towards +y.
  Problem p = at_origin(0.0, Vec2(1.2, 0), Vec2(0.5, 0));
  p.mode = CostMode::Follow;
  p.side = -1;  // clockwise
  Controls u = Controls::Zero();
  u[1] = 0.1;
  Terms t;
  eval(c, p, u, &t);
  const double angle = std::atan2(-1.2 * 0.01, 1.2 * 1.25);  // from (-1.2, 0) to (-1.25, 0.01)
  EXPECT_LT(angle, 0);
  EXPECT_NEAR(t.position, -250 * 1.2 * p.side * angle, 1e-12);
  EXPECT_LT(t.position, 0);  // the committed way round pays less
  p.side = 1;
  eval(c, p, u, &t);
  EXPECT_GT(t.position, 0);  // the other way round pays more
  p.side = 0;
  eval(c, p, u, &t);
  EXPECT_EQ(t.position, 0);
  p.side = -1;
  p.mode = CostMode::Track;  // Track mode has no way round
  eval(c, p, u, &t);
  EXPECT_EQ(t.position, 0);
}

TEST(NmpfcCost, MatesAndObstaclesWithTheCloseZone) {
  Config c = one_step();
  c.cost.w = only(&Weights::l3, 510);
  Problem p = at_origin(0, Vec2(3, 3));
  p.n_mates = 1;
  p.mates[0] = Mate{Vec2(1, 0), Vec2::Zero()};
  EXPECT_NEAR(eval(c, p, Controls::Zero()), 510 * (1 - 1 / 1.5), 1e-9);  // (18e) at 1 m
  c.cost.w.close = 2000;
  EXPECT_NEAR(eval(c, p, Controls::Zero()), 510 * (1 - 1 / 1.5), 1e-9);  // 1 m > d_close = 0.8
  p.mates[0].position = Vec2(0.5, 0);
  EXPECT_NEAR(eval(c, p, Controls::Zero()), 510 * (1 - 0.5 / 1.5) + 2000 * (1 - 0.5 / 0.8), 1e-9);
  // One-sided: a mate beyond D_M costs nothing; the printed |1 - d / D_M| charges it.
  p.mates[0].position = Vec2(3, 0);
  EXPECT_EQ(eval(c, p, Controls::Zero()), 0);
  c.cost.proximity = Proximity::Literal;
  EXPECT_NEAR(eval(c, p, Controls::Zero()), 510 * 1.0, 1e-9);

  // (18f): a disc of radius 0.5 at (0, 1): edge at 0.5 m, inside d_close_o = 0.55.
  Config o = one_step();
  o.cost.w = only(&Weights::l4, 500);
  o.cost.w.close = 2000;
  Problem q = at_origin(0, Vec2(3, 3));
  q.n_obstacles = 1;
  q.obstacles[0] = DiscObstacle{{0, 1}, 0.5};
  EXPECT_NEAR(eval(o, q, Controls::Zero()), 500 * (1 - 0.5 / 1.5) + 2000 * (1 - 0.5 / 0.55), 1e-9);
}

TEST(NmpfcCost, ADiscBehindARobotAroundAStillTargetFades) {
  // The robot on the ring (target 1.2 m east), a disc of radius 0.3 west of it.
  Config o = one_step();
  o.cost.w = only(&Weights::l4, 500);
  o.cost.w.close = 2000;
  const auto disc_at = [](double x, Vec2 target_velocity) {
    Problem q = at_origin(0, Vec2(1.2, 0), target_velocity);
    q.n_obstacles = 1;
    q.obstacles[0] = DiscObstacle{{x, 0}, 0.3};
    return q;
  };
  const auto unfaded = [](double edge) { return 500 * (1 - edge / 1.5) + 2000 * (1 - edge / 0.55); };
  // Centre 1.9 m from the target: its near edge 0.4 m = d_behind_o beyond the robot, no cost.
  EXPECT_EQ(o.cost.d_behind_o, 0.4);
  EXPECT_NEAR(eval(o, disc_at(-0.7, Vec2::Zero()), Controls::Zero()), 0, 1e-9);
  // 0.2 m beyond: half the weight.
  EXPECT_NEAR(eval(o, disc_at(-0.5, Vec2::Zero()), Controls::Zero()), 0.5 * unfaded(0.2), 1e-9);
  // Around a moving target (1 m/s, above moving_speed) and with d_behind_o = 0: the whole term.
  EXPECT_NEAR(eval(o, disc_at(-0.7, Vec2(0, 1)), Controls::Zero()), unfaded(0.4), 1e-9);
  o.cost.d_behind_o = 0;
  EXPECT_NEAR(eval(o, disc_at(-0.7, Vec2::Zero()), Controls::Zero()), unfaded(0.4), 1e-9);
  // A disc between the robot and the target costs in full.
  o.cost.d_behind_o = 0.4;
  EXPECT_NEAR(eval(o, disc_at(0.7, Vec2::Zero()), Controls::Zero()), unfaded(0.4), 1e-9);
}

TEST(NmpfcCost, EffortAndRest) {
  Config c = one_step();
  c.cost.w = only(&Weights::l5, 5);
  c.cost.nc = 1;
  Problem p = at_origin(0, Vec2(2, 0));
  p.previous = BodyCmd{0.2, 0, 0.1};
  Controls u = Controls::Zero();
  set_move(u, 0, BodyCmd{0.5, 0, 0});
  EXPECT_NEAR(eval(c, p, u), 5 * (0.3 + 0.1), 1e-12);  // (18g): |dv| + |dvn| + |dw|
  c.cost.np = 2;
  c.cost.nc = 2;
  set_move(u, 1, BodyCmd{0.5, 0.3, 0});
  EXPECT_NEAR(eval(c, p, u), 5 * (0.4 + 0.3), 1e-12);
  // Rest: velocity relative to the (static) target along and across the line of sight.
  Config r = one_step();
  r.cost.w = only(&Weights::rest, 20);
  Controls v = Controls::Zero();
  set_move(v, 0, BodyCmd{0.5, -0.2, 0});
  EXPECT_NEAR(eval(r, p, v), 20 * (0.5 + 0.2), 1e-12);
  // A robot moving with a moving target is at rest relative to it ...
  EXPECT_NEAR(eval(r, at_origin(0, Vec2(2, 0), Vec2(0.5, -0.2)), v), 0, 1e-12);
  // ... but a target slower than still_speed counts as still: rest means rest on the ground.
  Controls still = Controls::Zero();
  set_move(still, 0, BodyCmd{0.05, 0.02, 0});
  EXPECT_NEAR(eval(r, at_origin(0, Vec2(2, 0), Vec2(0.05, 0.02)), still), 20 * (0.05 + 0.02), 1e-12);
}

TEST(NmpfcCost, HorizonSumsFromN1ToNp) {
  Config c;
  c.cost.w = only(&Weights::l0, 505);
  c.cost.np = 3;
  c.cost.n1 = 2;
  c.cost.nc = 2;
  c.cost.T = 0.1;
  Controls u = Controls::Zero();
  set_move(u, 0, BodyCmd{1, 0, 0});
  set_move(u, 1, BodyCmd{1, 0, 0});
  // Positions 0.1, 0.2, 0.3 towards the target at 2 m; steps 2 and 3 cost |1.2 - 1.8| + |1.2 - 1.7|.
  EXPECT_NEAR(eval(c, at_origin(0, Vec2(2, 0)), u), 505 * 1.1, 1e-9);
}

TEST(NmpfcCost, TermsThatVanish) {
  Config c;
  Problem p = at_origin(0.3, Vec2(2, 1));  // static target, no obstacles
  p.n_mates = 2;
  p.mates[0] = Mate{Vec2(1, 1), Vec2(0.2, 0)};
  p.mates[1] = Mate{Vec2(-1, 0), Vec2(0, 0)};
  Controls u = Controls::Zero();
  set_move(u, 0, BodyCmd{0.4, 0.1, 0.2});
  set_move(u, 1, BodyCmd{0.5, 0.1, 0.3});
  for (double pv : {-1.0, 0.0, 0.5, 1.0}) {
    c.cost.p_val = pv;
    Terms t;
    eval(c, p, u, &t);
    EXPECT_EQ(t.position, 0) << "(18d) with a static target, P_val " << pv;
    EXPECT_EQ(t.obstacles, 0) << "(18f) without obstacles";
    EXPECT_GT(t.distance, 0);
  }
}

TEST(NmpfcCost, FacingWrapsAroundPi) {
  Config c = one_step();
  c.cost.w = only(&Weights::l1, 918);
  // Heading pi - 0.05; target bearing atan2(-0.1, -2) = -pi + atan(0.05): the short way round
  // is 0.05 + atan(0.05) = 0.0999583957 rad, not 2 pi minus that.
  Problem p = at_origin(kPi - 0.05, Vec2(-2, -0.1));
  Scene s;
  prepare(c, p, s);
  Controls g;
  const double f = cost_and_gradient(c.cost, s, Controls::Zero(), g);
  EXPECT_NEAR(f, 918 * 0.0999583957, 1e-6);
  EXPECT_LT(g[2], 0) << "turning counter-clockwise (across the seam) lowers the cost";
  // Mirror image: the gradient flips.
  prepare(c, at_origin(-kPi + 0.05, Vec2(-2, 0.1)), s);
  EXPECT_NEAR(cost_and_gradient(c.cost, s, Controls::Zero(), g), 918 * 0.0999583957, 1e-6);
  EXPECT_GT(g[2], 0);
}

TEST(NmpfcCost, PrintedFacingTermHasNoTurnRateGradient) {
  Config c;
  c.cost.w = only(&Weights::l1, 918);
  c.cost.facing = Facing::Current;
  Scene s;
  prepare(c, at_origin(1.0, Vec2(2, 0.5)), s);
  // Turning in place: with theta(k) the turn rate changes nothing the term sees.
  Controls u = Controls::Zero(), g;
  set_move(u, 0, BodyCmd{0, 0, 0.5});
  set_move(u, 1, BodyCmd{0, 0, 0.5});
  cost_and_gradient(c.cost, s, u, g);
  EXPECT_EQ(g[2], 0);
  EXPECT_EQ(g[5], 0);
  EXPECT_NE(g[1], 0);  // moving sideways changes the bearing
  c.cost.facing = Facing::Predicted;
  cost_and_gradient(c.cost, s, u, g);
  EXPECT_NE(g[2], 0);
}

namespace {

// Central differences of the cost in u with step h.
Controls central_differences(const CostSettings& c, const Scene& s, const Controls& u, int n, double h) {
  Controls g = Controls::Zero();
  for (int k = 0; k < n; ++k) {
    Controls a = u, b = u;
    a[k] += h;
    b[k] -= h;
    g[k] = (cost(c, s, a) - cost(c, s, b)) / (2 * h);
  }
  return g;
}

struct GradientCase {
  const char* name;
  CostMode mode;
  Merge merge;
  Proximity proximity;
  Facing facing;
  double smoothing;
  Uncertainty uncertainty = Uncertainty::Outside;
  int side = 0;  ///< Problem::side: the way-round push (side.h)
};

}  // namespace

TEST(NmpfcCost, ExactGradientMatchesCentralDifferences) {
  const GradientCase cases[] = {
      {"track", CostMode::Track, Merge::Information, Proximity::OneSided, Facing::Predicted, 0},
      {"follow", CostMode::Follow, Merge::Information, Proximity::OneSided, Facing::Predicted, 0},
      {"intersection", CostMode::Track, Merge::Intersection, Proximity::OneSided, Facing::Predicted, 0},
      {"literal", CostMode::Track, Merge::Information, Proximity::Literal, Facing::Current, 0},
      {"smooth", CostMode::Track, Merge::Information, Proximity::OneSided, Facing::Predicted, 1e-2},
      {"ranges", CostMode::Track, Merge::Information, Proximity::OneSided, Facing::Predicted, 0,
       Uncertainty::Ranges},
      {"bearings", CostMode::Track, Merge::Information, Proximity::OneSided, Facing::Predicted, 0,
       Uncertainty::Bearings},
      {"bearings, intersection", CostMode::Track, Merge::Intersection, Proximity::OneSided, Facing::Predicted,
       0, Uncertainty::Bearings},
      {"follow, way round", CostMode::Follow, Merge::Information, Proximity::OneSided, Facing::Predicted, 0,
       Uncertainty::Outside, -1},
  };
  std::mt19937 gen(11);
  std::uniform_real_distribution<double> u(-1, 1);
  for (const GradientCase& gc : cases) {
    int checked = 0, skipped = 0;
    double worst = 0;
    for (int trial = 0; trial < 60; ++trial) {
      Config c;
      c.cost.merge = gc.merge;
      c.cost.proximity = gc.proximity;
      c.cost.facing = gc.facing;
      c.cost.smoothing = gc.smoothing;
      c.cost.uncertainty = gc.uncertainty;
      c.cost.p_val = u(gen);
      c.cost.nc = 1 + trial % 3;
      c.cull = false;
      Problem p;
      p.mode = gc.mode;
      p.side = gc.side;
      p.pose = Pose{3 * u(gen), 3 * u(gen), 4 * u(gen)};
      p.previous = BodyCmd{u(gen), u(gen), u(gen)};
      // Half the trials with a still target (below moving_speed), where the spread term and the
      // rest term's still-ball reference act; the other half with a moving one, where (18d) does.
      const double v_scale = trial % 2 == 0 ? 0.1 : 1.0;
      p.center = TargetState{Vec2(2 * u(gen), 2 * u(gen)), v_scale * Vec2(u(gen), u(gen))};
      p.n_mates = 3;
      for (int j = 0; j < 3; ++j)
        p.mates[j] = Mate{p.pose.position() + 1.2 * Vec2(u(gen), u(gen)), Vec2(0.5 * u(gen), 0.5 * u(gen))};
      p.n_obstacles = 2;
      for (int l = 0; l < 2; ++l) {
        const Vec2 c = p.pose.position() + Vec2(u(gen), u(gen));
        p.obstacles[l] = DiscObstacle{{c.x(), c.y()}, 0.3};
      }
      Scene s;
      prepare(c, p, s);
      Controls x = Controls::Zero();
      for (int k = 0; k < 3 * c.cost.nc; ++k) x[k] = 1.2 * u(gen);
      Controls g;
      cost_and_gradient(c.cost, s, x, g);
      const int n = 3 * c.cost.nc;
      const Controls fd = central_differences(c.cost, s, x, n, 1e-6);
      // Where the step 2h gives another answer, a kink lies within the step: skip the point.
      const bool smooth_all =
          (fd - central_differences(c.cost, s, x, n, 2e-6)).norm() <= 1e-6 * std::max(1.0, fd.norm());
      for (int k = 3 * c.cost.nc; k < g.size(); ++k) EXPECT_EQ(g[k], 0);
      if (!smooth_all) {
        ++skipped;  // a kink within the difference step: central differences do not apply
        continue;
      }
      ++checked;
      const double rel = (g - fd).norm() / std::max(1.0, fd.norm());
      worst = std::max(worst, rel);
      EXPECT_LE(rel, 1e-6) << gc.name << " trial " << trial << "\n exact " << g.head(6).transpose()
                           << "\n fd    " << fd.head(6).transpose();
    }
    EXPECT_GE(checked, 50) << gc.name << ": too many points near kinks (" << skipped << ")";
    RecordProperty(std::string("worst_rel_err_") + gc.name, std::to_string(worst));
  }
}
