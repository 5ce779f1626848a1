// Contact queries against hand-computed geometry.
#include "components/geometry/shapes.h"

#include <gtest/gtest.h>

#include <cmath>

namespace cohort::geom {
namespace {

TEST(Shapes, DiscDiscPenetrationMatchesGeometry) {
  // Centres 0.3*sqrt(2) apart, radii 0.25 each: overlap 0.5 - 0.42426.
  const auto c = penetration(Shape::disc(0, 0, 0.25), Shape::disc(0.3, 0.3, 0.25));
  ASSERT_TRUE(c);
  EXPECT_NEAR(c->depth, 0.5 - 0.3 * std::sqrt(2.0), 1e-6);
  EXPECT_NEAR(c->nx, std::sqrt(0.5), 1e-6);  // from a towards b
  EXPECT_NEAR(c->ny, std::sqrt(0.5), 1e-6);
}

TEST(Shapes, SeparatedDiscsHaveNoContact) {
  EXPECT_FALSE(penetration(Shape::disc(0, 0, 0.25), Shape::disc(0.51, 0, 0.25)));
  EXPECT_FALSE(intersects(Shape::disc(0, 0, 0.25), Shape::disc(0, 0.501, 0.25)));
  EXPECT_TRUE(intersects(Shape::disc(0, 0, 0.25), Shape::disc(0, 0.499, 0.25)));
}

TEST(Shapes, LongWallPushesAlongItsNormal) {
  // A 12 m wall below a disc near its end: the normal is the wall's, not the centre line.
  const auto c = penetration(Shape::box(0, -4.25, 12, 0.5, 0), Shape::disc(5, -3.76, 0.25));
  ASSERT_TRUE(c);
  EXPECT_NEAR(c->depth, 0.01, 1e-6);
  EXPECT_NEAR(c->nx, 0.0, 1e-6);
  EXPECT_NEAR(c->ny, 1.0, 1e-6);
}

TEST(Shapes, DiscDeepNearTheEndOfAWallLeavesThroughTheNearestFace) {
  // The north wall of a 12 x 8 field (x in [-6.5, 6.5], y in [4, 4.5]) and a ball pressed 6 cm
  // into it near the field's corner: the way out is down, 6 cm, not 0.66 m out of the wall's end.
  const auto c = penetration(Shape::box(0, 4.25, 13, 0.5, 0), Shape::disc(5.95, 3.95, 0.11));
  ASSERT_TRUE(c);
  EXPECT_NEAR(c->depth, 0.06, 1e-12);
  EXPECT_NEAR(c->nx, 0.0, 1e-12);
  EXPECT_NEAR(c->ny, -1.0, 1e-12);
  // Its centre inside the wall: still out through the nearest face.
  const auto d = penetration(Shape::box(0, 4.25, 13, 0.5, 0), Shape::disc(6.3, 4.1, 0.11));
  ASSERT_TRUE(d);
  EXPECT_NEAR(d->depth, 0.11 + 0.1, 1e-12);
  EXPECT_NEAR(d->ny, -1.0, 1e-12);
  // Disc first: the normal turns round.
  const auto e = penetration(Shape::disc(5.95, 3.95, 0.11), Shape::box(0, 4.25, 13, 0.5, 0));
  ASSERT_TRUE(e);
  EXPECT_NEAR(e->ny, 1.0, 1e-12);
}

TEST(Shapes, DiscAtABoxCornerIsPushedAwayFromTheCorner) {
  // Unit box at the origin, disc centre (0.6, 0.6): 0.1414 from the corner, radius 0.25.
  const auto c = penetration(Shape::box(0, 0, 1, 1, 0), Shape::disc(0.6, 0.6, 0.25));
  ASSERT_TRUE(c);
  EXPECT_NEAR(c->depth, 0.25 - 0.1 * std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(c->nx, std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(c->ny, std::sqrt(0.5), 1e-12);
  EXPECT_FALSE(penetration(Shape::box(0, 0, 1, 1, 0), Shape::disc(0.7, 0.7, 0.25)));
}

TEST(Shapes, TurnedBoxUsesItsOwnAxes) {
  // A unit box turned 45 degrees reaches sqrt(0.5) along x: a disc of radius 0.25 at x = 0.9
  // overlaps it by 0.25 - (0.9 - 0.7071).
  const double k = std::atan(1.0);
  const auto c = penetration(Shape::box(0, 0, 1, 1, k), Shape::disc(0.9, 0, 0.25));
  EXPECT_FALSE(penetration(Shape::box(0, 0, 1, 1, 0), Shape::disc(0.9, 0, 0.25)));
  ASSERT_TRUE(c);
  EXPECT_NEAR(c->depth, 0.25 - (0.9 - std::sqrt(0.5)), 1e-5);  // the corner points at the disc
  EXPECT_NEAR(c->nx, 1.0, 1e-5);
}

TEST(Shapes, SegmentBlockedByDiscOnlyWhenItPassesThrough) {
  EXPECT_TRUE(intersects(Shape::segment(-1, 0.2, 1, 0.2), Shape::disc(0, 0, 0.25)));
  EXPECT_FALSE(intersects(Shape::segment(-1, 0.3, 1, 0.3), Shape::disc(0, 0, 0.25)));
  // The disc lies beyond the segment's end: no occlusion.
  EXPECT_FALSE(intersects(Shape::segment(0, 0, 1, 0), Shape::disc(1.4, 0, 0.25)));
  // Diagonal: distance from (0.6, 0.3) to the line y = x is 0.3 / sqrt(2) = 0.212.
  EXPECT_TRUE(intersects(Shape::segment(0, 0, 1, 1), Shape::disc(0.6, 0.3, 0.25)));
  EXPECT_FALSE(intersects(Shape::segment(0, 0, 1, 1), Shape::disc(0.7, 0.3, 0.25)));
}

TEST(Shapes, BoundingCircles) {
  EXPECT_NEAR(Shape::box(0, 0, 6, 8, 0.3).bounding_radius(), 5.0, 1e-12);
  EXPECT_NEAR(Shape::segment(0, 0, 2, 0).bounding_radius(), 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(Shape::segment(0, 0, 2, 4).cx(), 1.0);
  EXPECT_FALSE(may_touch(Shape::disc(0, 0, 1), Shape::disc(3, 0, 1)));
}

}  // namespace
}  // namespace cohort::geom
