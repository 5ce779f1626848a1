// Boxes and walls in the obstacle term (18f)/(19e): the signed edge distances of boundary.h and
// their gradients against hand-computed values and central differences, and the cost with them
// (hand values, culling, the exact gradient of the whole cost against central differences).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "components/nmpfc/boundary.h"
#include "components/nmpfc/cost.h"
#include "components/nmpfc/scene.h"

using namespace cohort::nmpfc;

namespace {

constexpr double kPiHalf = kPi / 2;

// A 2 x 1 m box at (1, 2) turned by 90 degrees: it spans x in [0.5, 1.5], y in [1, 3].
BoxObstacle turned_box() {
  return make_box(Vec2(1, 2), 2.0, 1.0, kPiHalf);
}

Vec2 numeric_gradient(const BoxObstacle& b, const Vec2& p, double h = 1e-7) {
  return Vec2(
      (box_distance(b, p + Vec2(h, 0)).distance - box_distance(b, p - Vec2(h, 0)).distance) / (2 * h),
      (box_distance(b, p + Vec2(0, h)).distance - box_distance(b, p - Vec2(0, h)).distance) / (2 * h));
}

}  // namespace

TEST(NmpfcBoundary, BoxDistanceByHand) {
  const BoxObstacle b = turned_box();
  // Beside the long side (x = 1.5): 0.5 m away, pushed along +x.
  EdgeDistance e = box_distance(b, Vec2(2.0, 2.0));
  EXPECT_NEAR(e.distance, 0.5, 1e-12);
  EXPECT_NEAR(e.gradient.x(), 1.0, 1e-12);
  EXPECT_NEAR(e.gradient.y(), 0.0, 1e-12);
  // Below the short side (y = 1): 0.25 m.
  e = box_distance(b, Vec2(1.2, 0.75));
  EXPECT_NEAR(e.distance, 0.25, 1e-12);
  EXPECT_NEAR(e.gradient.y(), -1.0, 1e-12);
  // Off the corner (1.5, 3) by (0.3, 0.4): 0.5 m along (0.6, 0.8).
  e = box_distance(b, Vec2(1.8, 3.4));
  EXPECT_NEAR(e.distance, 0.5, 1e-12);
  EXPECT_NEAR(e.gradient.x(), 0.6, 1e-12);
  EXPECT_NEAR(e.gradient.y(), 0.8, 1e-12);
  // Inside, 0.1 m from the side x = 0.5: -0.1, pointing out through that side.
  e = box_distance(b, Vec2(0.6, 2.2));
  EXPECT_NEAR(e.distance, -0.1, 1e-12);
  EXPECT_NEAR(e.gradient.x(), -1.0, 1e-12);
  EXPECT_NEAR(e.gradient.y(), 0.0, 1e-12);
  // A box turned by 45 degrees: a point on its diagonal axis 1 m beyond the unit square's side.
  const BoxObstacle d = make_box(Vec2(0, 0), 1.0, 1.0, kPi / 4);
  e = box_distance(d, Vec2(1.5 / std::sqrt(2.0), 1.5 / std::sqrt(2.0)));
  EXPECT_NEAR(e.distance, 1.0, 1e-12);
  EXPECT_NEAR(e.gradient.x(), 1 / std::sqrt(2.0), 1e-12);
}

TEST(NmpfcBoundary, WallsOfAField) {
  const auto walls = field_walls(-6, -4, 6, 4);
  const Vec2 p(5.5, -3.0);
  EXPECT_NEAR(wall_distance(walls[0], p).distance, 11.5, 1e-12);             // west, x = -6
  EXPECT_NEAR(wall_distance(walls[1], p).distance, 0.5, 1e-12);              // east, x = 6
  EXPECT_NEAR(wall_distance(walls[2], p).distance, 1.0, 1e-12);              // south, y = -4
  EXPECT_NEAR(wall_distance(walls[3], p).distance, 7.0, 1e-12);              // north, y = 4
  EXPECT_EQ(wall_distance(walls[1], p).gradient, Vec2(-1, 0));               // away from the east wall
  EXPECT_NEAR(wall_distance(walls[1], Vec2(6.2, 0)).distance, -0.2, 1e-12);  // beyond it
}

TEST(NmpfcBoundary, BoxGradientMatchesCentralDifferences) {
  std::mt19937 gen(5);
  std::uniform_real_distribution<double> u(-1, 1);
  int checked = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const BoxObstacle b =
        make_box(Vec2(u(gen), u(gen)), 0.2 + std::fabs(u(gen)), 0.2 + std::fabs(u(gen)), 4 * u(gen));
    const Vec2 p = b.center + 2.0 * Vec2(u(gen), u(gen));
    const Vec2 fd = numeric_gradient(b, p), fd2 = numeric_gradient(b, p, 2e-7);
    if ((fd - fd2).norm() > 1e-5) continue;  // on a kink (inside, equidistant from two sides)
    ++checked;
    EXPECT_LE((box_distance(b, p).gradient - fd).norm(), 1e-6) << "trial " << trial;
    EXPECT_NEAR(box_distance(b, p).gradient.norm(), 1.0, 1e-12);
  }
  EXPECT_GE(checked, 380);
}

namespace {

Config one_step() {
  Config c;
  c.cost.np = 1;
  c.cost.n1 = 1;
  c.cost.nc = 1;
  c.cost.w.a = c.cost.w.l0 = c.cost.w.l1 = c.cost.w.l2 = c.cost.w.l3 = c.cost.w.l5 = c.cost.w.rest = 0;
  c.cost.w.l4 = 500;
  c.cost.w.close = 2000;
  return c;
}

double eval(const Config& c, const Problem& p, Terms* t = nullptr) {
  Scene s;
  prepare(c, p, s);
  return cost(c.cost, s, Controls::Zero(), t);
}

}  // namespace

TEST(NmpfcBoundary, ObstacleTermWithABoxAndAWall) {
  Config c = one_step();
  Problem p;
  p.pose = Pose{0, 0, 0};
  p.center = TargetState{Vec2(3, 3), Vec2::Zero()};
  // A box whose edge is 1 m away: lambda_4 (1 - 1 / D_O), outside the close zone.
  p.n_boxes = 1;
  p.boxes[0] = make_box(Vec2(1.5, 0), 1.0, 4.0, 0);
  EXPECT_NEAR(eval(c, p), 500 * (1 - 1.0 / 1.5), 1e-9);
  // A wall 0.5 m away as well: its term (within d_wall = 0.7 m) plus the close zone (0.5 < 0.55).
  p.n_walls = 4;
  p.walls = field_walls(-0.5, -10, 10, 10);
  EXPECT_NEAR(eval(c, p), 500 * (1 - 1.0 / 1.5) + 500 * (1 - 0.5 / 0.7) + 2000 * (1 - 0.5 / 0.55), 1e-9);
  // Culled when out of reach, and the cost is the same without culling.
  Problem far = p;
  far.boxes[0] = make_box(Vec2(8, 0), 1.0, 1.0, 0);
  Scene s;
  prepare(c, far, s);
  EXPECT_EQ(s.n_boxes, 0);
  EXPECT_EQ(s.n_walls, 1);  // only the west wall is within D_O plus the reach
  Config nocull = c;
  nocull.cull = false;
  EXPECT_NEAR(eval(c, far), eval(nocull, far), 1e-12);
  Terms t;
  eval(c, p, &t);
  EXPECT_NEAR(t.obstacles, t.total, 1e-12);  // reported as (18f)
}

TEST(NmpfcBoundary, CostGradientWithBoxesAndWallsMatchesCentralDifferences) {
  std::mt19937 gen(17);
  std::uniform_real_distribution<double> u(-1, 1);
  int checked = 0;
  for (int trial = 0; trial < 60; ++trial) {
    Config c;
    c.cost.nc = 1 + trial % 3;
    c.cull = false;
    Problem p;
    p.mode = trial % 2 ? CostMode::Follow : CostMode::Track;
    p.pose = Pose{u(gen), u(gen), 4 * u(gen)};
    p.previous = BodyCmd{u(gen), u(gen), u(gen)};
    p.center = TargetState{Vec2(2 * u(gen), 2 * u(gen)), Vec2(u(gen), u(gen))};
    p.n_boxes = 2;
    for (int l = 0; l < 2; ++l)
      p.boxes[l] = make_box(p.pose.position() + 1.5 * Vec2(u(gen), u(gen)), 0.5 + std::fabs(u(gen)),
                            0.3 + std::fabs(u(gen)), 3 * u(gen));
    p.n_walls = 4;
    p.walls = field_walls(-1.6 + 0.3 * u(gen), -1.6 + 0.3 * u(gen), 1.6 + 0.3 * u(gen), 1.6 + 0.3 * u(gen));
    Scene s;
    prepare(c, p, s);
    Controls x = Controls::Zero();
    const int n = 3 * c.cost.nc;
    for (int k = 0; k < n; ++k) x[k] = 1.2 * u(gen);
    Controls g;
    cost_and_gradient(c.cost, s, x, g);
    auto fd = [&](double h) {
      Controls out = Controls::Zero();
      for (int k = 0; k < n; ++k) {
        Controls a = x, b = x;
        a[k] += h;
        b[k] -= h;
        out[k] = (cost(c.cost, s, a) - cost(c.cost, s, b)) / (2 * h);
      }
      return out;
    };
    const Controls f1 = fd(1e-6), f2 = fd(2e-6);
    if ((f1 - f2).norm() > 1e-6 * std::max(1.0, f1.norm())) continue;  // a kink within the step
    ++checked;
    EXPECT_LE((g - f1).norm() / std::max(1.0, f1.norm()), 1e-6) << "trial " << trial;
  }
  EXPECT_GE(checked, 45);
}
