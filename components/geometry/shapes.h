// Convex planar shapes and their contact queries, computed with libccd.
//
// The world is planar, but libccd works in 3D: every shape is extruded into a slab of the same
// height, so that penetration is always found sideways. The one libccd geometry of the component
// families: the plant's contacts and collision counting, the vision model's line of sight. An
// algorithm library (cohort_geometry) that any family may include; it knows neither Simbody nor
// the framework.
#pragma once

#include <optional>

namespace cohort::geom {

/// A convex shape in the world plane.
struct Shape {
  enum class Kind { Disc, Box, Segment };
  Kind kind = Kind::Disc;
  double x = 0;      ///< disc and box: centre; segment: first end [m]
  double y = 0;      ///< [m]
  double a = 0;      ///< disc: radius; box: half size along its own x; segment: second end x [m]
  double b = 0;      ///< box: half size along its own y; segment: second end y [m]
  double theta = 0;  ///< box: yaw of its own x axis [rad]

  static Shape disc(double cx, double cy, double radius);
  /// A box of full sizes sx by sy [m] centred at (cx, cy), turned by theta [rad].
  static Shape box(double cx, double cy, double sx, double sy, double theta);
  static Shape segment(double ax, double ay, double bx, double by);

  /// Centre used by the queries (segment: midpoint) [m].
  double cx() const;
  double cy() const;
  /// Radius of a circle about (cx, cy) that holds the whole shape [m].
  double bounding_radius() const;
  /// Half extents of the axis-aligned box about (cx, cy) that holds the whole shape [m].
  double half_extent_x() const;
  double half_extent_y() const;
};

/// How two shapes overlap.
struct Contact {
  double depth = 0;  ///< how far b must move along the normal to only touch a [m]
  double nx = 0;     ///< unit normal, pointing from a towards b
  double ny = 0;
  double px = 0;  ///< a point in the overlap where the contact force acts [m]
  double py = 0;
};

/// Whether the axis-aligned bounding boxes of a and b overlap: a cheap test that rules most
/// pairs out (also a long wall, whose bounding circle would cover the field).
bool may_touch(const Shape& a, const Shape& b);

/// Whether a and b overlap (libccd MPR; touching counts).
bool intersects(const Shape& a, const Shape& b);

/// The overlap of a and b, or nothing when they are apart: the least translation, in closed form
/// for disc-disc and disc-box pairs (the plant's bodies are discs), libccd MPR otherwise.
std::optional<Contact> penetration(const Shape& a, const Shape& b);

}  // namespace cohort::geom
