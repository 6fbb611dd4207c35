#include "ccnbd/meshes/chevron_geometry.hpp"

#include "ccnbd/core/error.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace ccnbd::meshes
{
namespace
{
std::string mm(double v)
{
  std::ostringstream os;
  os.precision(6);
  os << v * 1e3 << " mm";
  return os.str();
}

void require_positive(const char* name, double v)
{
  if (!(v > 0) || !std::isfinite(v))
    throw GeometryError(std::string("chevron geometry: ") + name + " = " + mm(v) +
                        " must be positive (valid range (0, inf))");
}
} // namespace

ChevronGeometry ChevronGeometry::from_notch(double R, double B, double a0, double a1)
{
  require_positive("R", R);
  require_positive("B", B);
  require_positive("a0", a0);
  require_positive("a1", a1);
  if (a1 >= R)
    throw GeometryError("chevron geometry: a1 = " + mm(a1) + " must be smaller than R = " + mm(R) +
                        " (valid range (a0, R))");
  if (a0 >= a1)
    throw GeometryError("chevron geometry: a0 = " + mm(a0) + " must be smaller than a1 = " +
                        mm(a1) + " (valid range (0, a1))");
  ChevronGeometry g;
  g.R  = R;
  g.B  = B;
  g.a0 = a0;
  g.a1 = a1;
  g.zc = (a1 * a1 - a0 * a0 + 0.25 * B * B) / B;
  g.Rs = std::sqrt(a0 * a0 + g.zc * g.zc);
  if (g.zc < 0.5 * B)
    throw GeometryError("chevron geometry: a1 = " + mm(a1) + " and a0 = " + mm(a0) +
                        " put the saw centre inside the disc (zc = " + mm(g.zc) + " < B/2 = " +
                        mm(0.5 * B) + "); a circular saw from the faces needs a1^2 - a0^2 >= B^2/4,"
                        " i.e. a1 >= " + mm(std::sqrt(a0 * a0 + 0.25 * B * B)));
  return g;
}

ChevronGeometry ChevronGeometry::from_saw(double R, double B, double Rs, double depth)
{
  require_positive("R", R);
  require_positive("B", B);
  require_positive("Rs", Rs);
  require_positive("cut depth", depth);
  if (depth > Rs)
    throw GeometryError("chevron geometry: cut depth = " + mm(depth) +
                        " exceeds the saw radius Rs = " + mm(Rs) + " (valid range (B/2, Rs])");
  if (depth <= 0.5 * B)
    throw GeometryError("chevron geometry: cut depth = " + mm(depth) +
                        " does not reach mid-thickness B/2 = " + mm(0.5 * B) +
                        ", so the cuts cannot reach a0 (valid range (B/2, Rs])");
  const double zc = Rs + 0.5 * B - depth;
  const double a0 = std::sqrt(Rs * Rs - zc * zc);
  const double a1 = std::sqrt(Rs * Rs - (zc - 0.5 * B) * (zc - 0.5 * B));
  if (a1 >= R)
    throw GeometryError("chevron geometry: the cut (Rs = " + mm(Rs) + ", depth " + mm(depth) +
                        ") reaches a1 = " + mm(a1) + " >= R = " + mm(R) +
                        ": it would cut through the rim");
  return from_notch(R, B, a0, a1);
}

double ChevronGeometry::ligament_width(double a) const
{
  if (a <= a0)
    return 0.0;
  if (a >= a1)
    return B;
  return std::clamp(2.0 * (zc - std::sqrt(Rs * Rs - a * a)), 0.0, B);
}

double ChevronGeometry::crack_length_for_width(double b) const
{
  const double bb = std::clamp(b, 0.0, B);
  const double s  = zc - 0.5 * bb;
  return std::sqrt(std::max(0.0, Rs * Rs - s * s));
}

double ChevronGeometry::notch_half_length(double z) const
{
  const double d = zc - std::min(std::abs(z), 0.5 * B);
  return std::sqrt(std::max(0.0, Rs * Rs - d * d));
}

double ChevronGeometry::ligament_area(double a) const
{
  const auto F = [this](double s) {
    return 0.5 * (s * std::sqrt(std::max(0.0, Rs * Rs - s * s)) + Rs * Rs * std::asin(s / Rs));
  };
  const double top = std::min(a, a1);
  if (top <= a0)
    return 0.0;
  double area = 2.0 * (zc * (top - a0) - F(top) + F(a0));
  if (a > a1)
    area += B * (a - a1);
  return area;
}

double ChevronGeometry::straight_front_for_area(double A) const
{
  if (!(A > 0))
    return a0;
  if (A >= ligament_area(a1))
    return a1 + (A - ligament_area(a1)) / B;
  double lo = a0, hi = a1;
  for (int i = 0; i < 100; ++i)
  {
    const double m = 0.5 * (lo + hi);
    (ligament_area(m) < A ? lo : hi) = m;
  }
  return 0.5 * (lo + hi);
}
} // namespace ccnbd::meshes
