// The camera model against eq. 16-17 and hand-computed geometry.
#include <gtest/gtest.h>

#include <cmath>

#include "components/vision/camera.h"

namespace cohort::vision {
namespace {

const double kPi = std::acos(-1.0);

TEST(ObservationModel, PolarVariancesAreEq16) {
  const PolarVariances v = polar_variances(2.0, 0.01, 0.003);
  EXPECT_DOUBLE_EQ(v.d, 0.01 * 4.0);
  EXPECT_DOUBLE_EQ(v.phi, 0.003 / 2.0);
}

TEST(ObservationModel, CanonicalConstantsAreEq17) {
  const double ka = 0.02, kb = 0.004;
  const double k2 = kb + ka * kb;
  EXPECT_DOUBLE_EQ(ka_from(ka), ka);
  EXPECT_NEAR(kb_from(ka, k2), kb, 1e-15);
}

TEST(ObservationModel, WorldCovarianceIsEq17Rotated) {
  // Along the line of sight K1 d^2 = 0.04, across K2 d = 0.0024.
  const Cov c0 = world_covariance(2.0, 0.0, 0.01, 0.0012);
  EXPECT_NEAR(c0.xx, 0.04, 1e-15);
  EXPECT_NEAR(c0.yy, 0.0024, 1e-15);
  EXPECT_NEAR(c0.xy, 0.0, 1e-15);
  const Cov c90 = world_covariance(2.0, kPi / 2, 0.01, 0.0012);
  EXPECT_NEAR(c90.xx, 0.0024, 1e-15);
  EXPECT_NEAR(c90.yy, 0.04, 1e-15);
  const Cov c45 = world_covariance(2.0, kPi / 4, 0.01, 0.0012);
  EXPECT_NEAR(c45.xx, 0.5 * (0.04 + 0.0024), 1e-15);
  EXPECT_NEAR(c45.xy, 0.5 * (0.04 - 0.0024), 1e-15);
  EXPECT_NEAR(c45.det(), 0.04 * 0.0024, 1e-15);  // rotation keeps the determinant
}

TEST(ObservationModel, CovarianceStaysFiniteOnTopOfTheTarget) {
  const Cov c = world_covariance(0.0, 0.3, 0.01, 0.0012);
  EXPECT_GT(c.det(), 0.0);
}

TEST(Camera, ExactWithoutNoise) {
  CameraSettings cam;
  Rng rng(1);
  const Pose me{1.0, 2.0, kPi / 2};
  const Detection d = observe(cam, me, true, 4.0, 6.0, {}, rng);
  ASSERT_TRUE(d.visible);
  EXPECT_EQ(d.why, Detection::Why::Seen);
  EXPECT_NEAR(d.d, 5.0, 1e-12);
  EXPECT_NEAR(d.phi, std::atan2(4.0, 3.0) - kPi / 2, 1e-12);  // bearing from the robot's +x
  EXPECT_NEAR(d.wx, 4.0, 1e-12);
  EXPECT_NEAR(d.wy, 6.0, 1e-12);
  const Cov expected = world_covariance(5.0, std::atan2(4.0, 3.0), cam.k1, cam.k2);
  EXPECT_NEAR(d.cov.xx, expected.xx, 1e-15);
  EXPECT_NEAR(d.cov.xy, expected.xy, 1e-15);
}

TEST(Camera, RangeAndAbsence) {
  CameraSettings cam;
  cam.max_range = 3.0;
  Rng rng(1);
  EXPECT_EQ(observe(cam, {}, true, 3.1, 0, {}, rng).why, Detection::Why::OutOfRange);
  EXPECT_TRUE(observe(cam, {}, true, 2.9, 0, {}, rng).visible);
  EXPECT_EQ(observe(cam, {}, false, 1, 0, {}, rng).why, Detection::Why::Absent);
}

TEST(Camera, TeammatesAndObstaclesHideTheTarget) {
  CameraSettings cam;
  Rng rng(1);
  // A mate 0.2 m off the line of sight (radius 0.25) hides the ball; 0.3 m off it does not.
  EXPECT_EQ(observe(cam, {}, true, 4, 0, {Blocker::disc(2, 0.2, 0.25)}, rng).why, Detection::Why::Occluded);
  EXPECT_TRUE(observe(cam, {}, true, 4, 0, {Blocker::disc(2, 0.3, 0.25)}, rng).visible);
  // Beyond the ball it hides nothing.
  EXPECT_TRUE(observe(cam, {}, true, 4, 0, {Blocker::disc(4.5, 0, 0.25)}, rng).visible);
  // A box turned 45 degrees reaches 0.707 from its centre along y.
  EXPECT_EQ(observe(cam, {}, true, 4, 0, {Blocker::rect(2, 0.6, 1, 1, kPi / 4)}, rng).why,
            Detection::Why::Occluded);
  EXPECT_TRUE(observe(cam, {}, true, 4, 0, {Blocker::rect(2, 0.6, 1, 1, 0)}, rng).visible);
  cam.occlusion = false;
  EXPECT_TRUE(observe(cam, {}, true, 4, 0, {Blocker::disc(2, 0, 0.25)}, rng).visible);
}

TEST(Camera, NoiseHasTheVariancesOfEq16) {
  CameraSettings cam;
  cam.noise = true;
  cam.k1 = 0.01;
  cam.k2 = 0.003;
  Rng rng(42);
  const double d0 = 3.0;
  const int n = 40000;
  double sd = 0, sdd = 0, sp = 0, spp = 0;
  for (int i = 0; i < n; ++i) {
    const Detection d = observe(cam, {}, true, d0, 0, {}, rng);
    sd += d.d, sdd += d.d * d.d, sp += d.phi, spp += d.phi * d.phi;
  }
  const double md = sd / n, mp = sp / n;
  EXPECT_NEAR(md, d0, 0.01);
  EXPECT_NEAR(mp, 0.0, 0.002);
  EXPECT_NEAR(sdd / n - md * md, ka_from(cam.k1) * d0 * d0, 0.05 * 0.09);
  EXPECT_NEAR(spp / n - mp * mp, kb_from(cam.k1, cam.k2) / d0, 0.05 * 0.001);
}

TEST(Camera, DropoutsAndFalseDetectionsHappenAtTheirRates) {
  CameraSettings cam;
  cam.dropout = 0.3;
  Rng rng(7);
  int dropped = 0;
  for (int i = 0; i < 10000; ++i)
    dropped += observe(cam, {}, true, 2, 0, {}, rng).why == Detection::Why::Dropped;
  EXPECT_NEAR(dropped / 10000.0, 0.3, 0.02);
  cam.dropout = 0;
  cam.false_rate = 0.1;
  cam.max_range = 5;
  int fake = 0;
  for (int i = 0; i < 10000; ++i) {
    const Detection d = observe(cam, {}, false, 0, 0, {}, rng);  // no target at all
    if (d.why == Detection::Why::False) {
      ++fake;
      EXPECT_TRUE(d.visible);
      EXPECT_LE(d.d, 5.0);
    }
  }
  EXPECT_NEAR(fake / 10000.0, 0.1, 0.01);
}

TEST(Rng, SameSeedSameStream) {
  Rng a(5), b(5), c(6);
  for (int i = 0; i < 10; ++i) {
    const double x = a.normal();
    EXPECT_EQ(x, b.normal());
    EXPECT_NE(x, c.normal());
  }
}

}  // namespace
}  // namespace cohort::vision
