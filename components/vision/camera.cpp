#include "components/vision/camera.h"

#include <algorithm>
#include <cmath>

namespace cohort::vision {
namespace {

constexpr double kPi = 3.14159265358979323846;

double wrap(double a) {
  a = std::remainder(a, 2 * kPi);
  return a <= -kPi ? a + 2 * kPi : a;
}

// Fills the world position and covariance of a measurement [d, phi] from a pose.
void project(const CameraSettings& cam, const Pose& p, Detection& det) {
  const double bearing = p.theta + det.phi;
  det.wx = p.x + det.d * std::cos(bearing);
  det.wy = p.y + det.d * std::sin(bearing);
  det.cov = world_covariance(det.d, bearing, cam.k1, cam.k2);
}

}  // namespace

Detection observe(const CameraSettings& cam, const Pose& self, bool present, double tx, double ty,
                  const std::vector<Blocker>& blockers, Rng& rng) {
  Detection det;
  // The pose the robot believes it has: its localisation.
  Pose believed = self;
  if (cam.noise && (cam.pose_sigma > 0 || cam.heading_sigma > 0)) {
    believed.x += cam.pose_sigma * rng.normal();
    believed.y += cam.pose_sigma * rng.normal();
    believed.theta += cam.heading_sigma * rng.normal();
  }
  if (cam.false_rate > 0 && rng.uniform() < cam.false_rate) {
    const double range = std::min(cam.max_range, 8.0);
    det.why = Detection::Why::False;
    det.visible = true;
    det.d = 0.3 + (range - 0.3) * rng.uniform();
    det.phi = wrap(2 * kPi * rng.uniform());
    project(cam, believed, det);
    return det;
  }
  if (!present) return det;
  const double dx = tx - self.x, dy = ty - self.y;
  const double d = std::sqrt(dx * dx + dy * dy);
  if (d > cam.max_range) {
    det.why = Detection::Why::OutOfRange;
    return det;
  }
  if (cam.occlusion && blocked(self.x, self.y, tx, ty, blockers)) {
    det.why = Detection::Why::Occluded;
    return det;
  }
  if (cam.dropout > 0 && rng.uniform() < cam.dropout) {
    det.why = Detection::Why::Dropped;
    return det;
  }
  det.why = Detection::Why::Seen;
  det.visible = true;
  det.d = d;
  det.phi = wrap(std::atan2(dy, dx) - self.theta);
  if (cam.noise) {
    const PolarVariances v = polar_variances(d, ka_from(cam.k1), kb_from(cam.k1, cam.k2));
    det.d = std::max(0.0, d + std::sqrt(v.d) * rng.normal());
    det.phi = wrap(det.phi + std::sqrt(v.phi) * rng.normal());
  }
  project(cam, believed, det);
  return det;
}

}  // namespace cohort::vision
