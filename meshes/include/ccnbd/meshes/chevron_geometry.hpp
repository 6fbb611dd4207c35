// Geometry of the cracked chevron notched Brazilian disc (CCNBD), without gmsh.
//
// Coordinates (docs/geometry.md, used everywhere in the toolkit): the disc axis is z, the faces
// are z = +-B/2; the crack (notch) plane is y = 0; the diametral load acts along x. The chevron
// notch is cut from both faces by a circular saw of radius Rs whose axis is parallel to y and
// whose centre sits at (0, 0, +-zc), outside the specimen (zc >= B/2). A point (x, 0, z) of the
// crack plane is cut by the saw at +zc when x^2 + (z - zc)^2 < Rs^2. Hence
//   mid-thickness notch half-length a0:  a0^2 + zc^2 = Rs^2
//   face notch half-length a1:           a1^2 + (zc - B/2)^2 = Rs^2
//   => zc = (a1^2 - a0^2 + B^2/4) / B,   Rs = sqrt(a0^2 + zc^2)
// At crack length a (a0 <= a <= a1) the uncut ligament spans |z| <= zc - sqrt(Rs^2 - a^2), so
// its width is b(a) = 2 (zc - sqrt(Rs^2 - a^2)): 0 at a0 and B at a1; the edges are arcs.
// The saw penetration depth h (from each face along z) is h = Rs - (zc - B/2).
#pragma once

#include "ccnbd/core/specimen.hpp"

namespace ccnbd::meshes
{
struct ChevronGeometry
{
  double R  = 0; ///< disc radius [m]
  double B  = 0; ///< thickness [m]
  double a0 = 0; ///< notch half-length at mid-thickness [m]
  double a1 = 0; ///< notch half-length at the faces [m]
  double Rs = 0; ///< saw radius [m]
  double zc = 0; ///< distance of each saw centre from the mid-thickness plane [m]

  /// From (R, B, a0, a1): derives Rs and zc. Throws GeometryError for a1 >= R, a0 >= a1,
  /// non-positive values, or a notch that puts the saw centre inside the disc (zc < B/2).
  static ChevronGeometry from_notch(double R, double B, double a0, double a1);
  /// The notch of a specimen of a specimen file: from_notch(R, B, a0, a1).
  static ChevronGeometry of(const Specimen& s) { return from_notch(s.R, s.B, s.a0(), s.a1()); }

  /// The inverse: from (R, B, Rs, cut depth h per face). Throws GeometryError when the cut does
  /// not pass mid-thickness (h <= B/2, no a0), h > Rs, or the cut reaches the rim (a1 >= R).
  static ChevronGeometry from_saw(double R, double B, double Rs, double depth);

  double cut_depth() const { return Rs - (zc - 0.5 * B); }

  /// Ligament width b(a) [m]: 0 for a <= a0, B for a >= a1.
  double ligament_width(double a) const;
  /// Half-width of the uncut ligament at crack length a, z_edge(a) = b(a)/2 [m].
  double ligament_half_width(double a) const { return 0.5 * ligament_width(a); }
  /// The crack length a at which the ligament has width b (0 <= b <= B): inverse of b(a).
  double crack_length_for_width(double b) const;
  /// Notch half-length (x extent of the saw cut) at thickness coordinate z, |z| <= B/2.
  double notch_half_length(double z) const;
  /// Area of the uncut ligament between a0 and a (one side of the disc centre) [m^2].
  double ligament_area(double a) const;
  /// The crack length of the straight through-thickness front that cuts `area` (one side) of
  /// the ligament: the inverse of ligament_area (bisection; past a1 the area grows by B per
  /// unit a); a0 for area <= 0.
  double straight_front_for_area(double area) const;
};
} // namespace ccnbd::meshes
