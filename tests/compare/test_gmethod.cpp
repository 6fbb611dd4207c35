// G-method: outline and area from synthetic AE clouds sampled from known concave fronts; the
// energy-area regression on synthetic data with a known G.
#include "ccnbd/compare/gmethod.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>

using namespace ccnbd;
using namespace ccnbd::compare;

namespace
{
// C-8 geometry (Table 1).
const auto geo = meshes::ChevronGeometry::from_notch(36.9e-3, 30.5e-3, 0.241 * 36.9e-3,
                                                     0.727 * 36.9e-3);

using Front = std::function<double(double)>; // x of the front at thickness z

// Area between the notch edge and the front, both sides, by fine midpoint integration.
double true_area(const Front& f)
{
  const int n = 20000;
  double    a = 0;
  for (int k = 0; k < n; ++k)
  {
    const double z = -0.5 * geo.B + (k + 0.5) * geo.B / n;
    a += 2 * std::max(0.0, f(z) - geo.notch_half_length(z)) * geo.B / n;
  }
  return a;
}

// Events spread evenly over the cracked region on both sides, with Gaussian location noise of
// `noise` [m] and a fraction `outliers` of stray events anywhere in the ligament ahead.
std::vector<AeEvent> cloud(const Front& f, int n, double noise, double outliers, unsigned seed)
{
  std::mt19937                           rng(seed);
  std::uniform_real_distribution<double> uz(-0.5 * geo.B, 0.5 * geo.B), ux(0.0, geo.R), u01(0, 1);
  std::normal_distribution<double>       gn(0.0, noise);
  std::vector<AeEvent>                   ev;
  while (static_cast<int>(ev.size()) < n)
  {
    const double side  = u01(rng) < 0.5 ? 1.0 : -1.0;
    const bool   stray = u01(rng) < outliers;
    double       z, x;
    do // rejection sampling in the cracked region, or anywhere ahead of it for a stray event
    {
      z = uz(rng);
      x = ux(rng);
    } while (x < geo.notch_half_length(z) || (stray ? x < f(z) : x > f(z)));
    ev.push_back({0, side * (x + gn(rng)), 0.0, std::clamp(z + gn(rng), -0.5 * geo.B, 0.5 * geo.B)});
  }
  return ev;
}

std::vector<std::array<double, 2>> points(const std::vector<AeEvent>& ev)
{
  std::vector<std::array<double, 2>> p;
  for (const auto& e : ev)
    p.push_back({e.x, e.z});
  return p;
}
} // namespace

TEST(GMethodOutline, AreaOfKnownConcaveFrontsWithin2Percent)
{
  const double R = geo.R, B = geo.B;
  const std::vector<std::pair<const char*, Front>> fronts = {
    {"straight at 0.6 R", [R](double) { return 0.6 * R; }},
    {"bulging forward at mid-thickness",
     [R, B](double z) { return 0.55 * R + 0.1 * R * (1 - std::pow(2 * z / B, 2)); }},
    {"leading along the chevron edges",
     [R, B](double z) { return 0.5 * R + 0.15 * R * std::pow(2 * z / B, 2); }},
  };
  for (const auto& [name, f] : fronts)
  {
    const auto   ev    = cloud(f, 4000, 0.2e-3, 0.02, 7);
    const auto   o     = detect_outline(ev, geo, OutlineRule{});
    const double truth = true_area(f);
    EXPECT_NEAR(o.cracked_area / truth, 1.0, 0.02) << name << ": " << o.cracked_area << " vs " << truth;
    // The notch lies inside the closed outline.
    EXPECT_GT(o.outline_area, o.cracked_area) << name;
    // The convex hull of the same events fills the chevron's V and overestimates the area.
    const double notch_in_hull = convex_hull_area(points(ev)) - o.cracked_area;
    EXPECT_GT(convex_hull_area(points(ev)), 1.1 * o.outline_area) << name << " " << notch_in_hull;
  }
}

TEST(GMethodOutline, TooFewEventsMeanNoCrack)
{
  const auto o = detect_outline({{0, 0.02, 0, 0.0}}, geo, OutlineRule{});
  EXPECT_DOUBLE_EQ(o.cracked_area, 0.0);
  EXPECT_EQ(o.front_pos.size(), 12u);
  EXPECT_NEAR(o.front_pos[6], geo.notch_half_length(o.z[6]), 1e-15);
}

TEST(GMethodOutline, SymmetricOutlineFoldsAOneSidedCrack)
{
  // A straight front at 0.5 R on the -x side only (as the DEM's cracks often grow at the peak):
  // the +x front is empty, the symmetric outline puts the mean of the two sides on both, and its
  // polyline carries the crack on the +x side for the FEM.
  const Front f = [](double) { return 0.5 * geo.R; };
  auto        ev = cloud(f, 3000, 0.0, 0.0, 3);
  for (auto& e : ev)
    e.x = -std::abs(e.x);
  const auto o = detect_outline(ev, geo, OutlineRule{});
  EXPECT_TRUE(front_polyline(o, geo, +1).empty());
  const auto s = symmetric_outline(o);
  for (std::size_t k = 0; k < o.z.size(); ++k)
  {
    EXPECT_DOUBLE_EQ(s.front_pos[k], 0.5 * (o.front_pos[k] + o.front_neg[k]));
    EXPECT_DOUBLE_EQ(s.front_neg[k], s.front_pos[k]);
    EXPECT_EQ(s.events_pos[k], o.events_pos[k] + o.events_neg[k]);
  }
  const auto p = front_polyline(s, geo, +1);
  ASSERT_FALSE(p.empty());
  for (const auto& q : p) // between the notch edge at z and the one-sided front
    EXPECT_LE(q[0], 0.5 * geo.R + 1e-12);
  // Both sides cracked alike: folding changes nothing.
  const auto both = detect_outline(cloud(f, 3000, 0.0, 0.0, 4), geo, OutlineRule{});
  const auto fold = symmetric_outline(both);
  for (std::size_t k = 0; k < both.z.size(); ++k)
    EXPECT_NEAR(fold.front_pos[k], both.front_pos[k], 0.03 * geo.R) << k;
}

TEST(GMethodOutline, CriticalFrontKeepsTheLongestRunOfCrackedSlices)
{
  // A front at 0.5 R over the middle slices, plus an isolated cracked face slice (damage near a
  // face, as in the coarse C-12 and C-35 runs) behind an uncracked one: the face slice is reset
  // to the notch edge, the run in the middle is kept as it is.
  const Front f  = [](double) { return 0.5 * geo.R; };
  auto        o  = detect_outline(cloud(f, 3000, 0.0, 0.0, 5), geo, OutlineRule{});
  const auto  n  = o.z.size();
  const auto  lo = [&](std::size_t k) { return geo.notch_half_length(o.z[k]); };
  std::size_t first = n, last = 0;
  for (std::size_t k = 0; k < n; ++k)
    if (o.front_pos[k] > lo(k))
      first = std::min(first, k), last = std::max(last, k);
  ASSERT_LT(last + 2, n); // room for an uncracked slice and the isolated one at the face side
  const std::size_t iso = last + 2;
  o.front_pos[iso] = o.front_neg[iso] = 0.84 * geo.R;
  o.events_pos[iso] = o.events_neg[iso] = 5;
  const auto c = critical_front_outline(o, geo);
  EXPECT_DOUBLE_EQ(c.front_pos[iso], lo(iso));
  for (std::size_t k = first; k <= last; ++k)
    EXPECT_DOUBLE_EQ(c.front_pos[k], 0.5 * (o.front_pos[k] + o.front_neg[k])) << k;
  for (const auto& q : front_polyline(c, geo, +1))
    EXPECT_LT(q[0], 0.6 * geo.R);
}

TEST(GMethodOutline, PolygonAreaAndHull)
{
  const std::vector<std::array<double, 2>> square = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  EXPECT_DOUBLE_EQ(polygon_area(square), 1.0);
  // An L-shape: hull adds the missing corner.
  const std::vector<std::array<double, 2>> L = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  EXPECT_DOUBLE_EQ(polygon_area(L), 3.0);
  EXPECT_DOUBLE_EQ(convex_hull_area(L), 3.5);
}

namespace
{
// A synthetic test: the force rises to a peak and falls; the area grows steadily from the start;
// E_s = G A + c + noise.
std::vector<EnergySample> synthetic(double G, int n, int peak, double noise, unsigned seed)
{
  std::mt19937                     rng(seed);
  std::normal_distribution<double> gn(0.0, noise);
  std::vector<EnergySample>        s;
  for (int i = 0; i < n; ++i)
  {
    EnergySample e;
    e.step            = 100 * i;
    e.force           = 5000.0 * std::exp(-std::pow((i - peak) / (0.3 * n), 2));
    e.area            = 1e-6 * i;
    e.fracture_energy = G * e.area + 1e-5 + gn(rng);
    s.push_back(e);
  }
  return s;
}
} // namespace

TEST(GMethodRegression, RecoversAKnownSlopeWithTable3Statistics)
{
  const auto r = regress_energy_area(synthetic(93.0, 600, 300, 2e-6, 3), 7, 60, 0.8);
  ASSERT_EQ(r.groups.size(), 7u);
  EXPECT_EQ(r.peak_index, 300);
  EXPECT_TRUE(r.warnings.empty()) << r.warnings.front();
  EXPECT_EQ(r.groups[0].fit.n, 121);
  EXPECT_EQ(r.groups[6].fit.n, 2 * 239 + 1); // 0.8 x 299 samples after the peak
  for (const auto& g : r.groups)
  {
    EXPECT_NEAR(g.fit.slope, 93.0, 4 * g.fit.slope_se + 1e-9) << g.index;
    EXPECT_GT(g.fit.r2, 0.99);
    EXPECT_LT(g.fit.p_value, 1e-50);
  }
  EXPECT_NEAR(r.G_mean, 93.0, 0.5);
}

TEST(GMethodRegression, FlagsWhereTheMethodFails)
{
  // Peak 10 samples from the end: the windows run past the data.
  auto r = regress_energy_area(synthetic(93.0, 200, 190, 1e-6, 1), 7, 20, 1.0);
  ASSERT_FALSE(r.warnings.empty());
  EXPECT_NE(r.warnings[0].find("runs past the end of the data"), std::string::npos);
  // An area that does not grow.
  auto s = synthetic(93.0, 100, 50, 1e-6, 2);
  for (auto& e : s)
    e.area = 1e-5;
  r = regress_energy_area(s, 3, 5, 1.0);
  EXPECT_TRUE(r.groups.empty());
  ASSERT_FALSE(r.warnings.empty());
  EXPECT_NE(r.warnings[0].find("does not grow"), std::string::npos) << r.warnings[0];
  // An area that shrinks within the window, and an energy uncorrelated with area.
  s = synthetic(93.0, 100, 50, 1e-6, 2);
  s[50].area = 0;
  for (auto& e : s)
    e.fracture_energy = 1e-3 * std::sin(e.step);
  r = regress_energy_area(s, 3, 5, 1.0);
  bool decreasing = false, poor = false;
  for (const auto& w : r.warnings)
  {
    decreasing = decreasing || w.find("decreases") != std::string::npos;
    poor       = poor || w.find("poor linearity") != std::string::npos;
  }
  EXPECT_TRUE(decreasing);
  EXPECT_TRUE(poor);
  EXPECT_FALSE(regress_energy_area({}, 7).warnings.empty());
}

// The clean-cut fracture energy 3 phi Z lambda^2 r sigma^2 / (8 E_b) (docs/gmethod-study.md):
// the level-1 packing of the resolution study (phi 0.5708, Z 6.063, r 1.27 mm, Table 2 bonds)
// gives 277.06 J/m^2 (by hand), and the energy is proportional to r and lambda^2.
TEST(GMethodResolution, CleanCutEnergyByHandAndItsScaling)
{
  const double G = clean_cut_fracture_energy(0.5708, 6.063, 1.0, 1.27e-3, 20.5e6, 2.5e9);
  EXPECT_NEAR(G, 277.060, 1e-3);
  EXPECT_NEAR(clean_cut_fracture_energy(0.5708, 6.063, 1.0, 0.37e-3, 20.5e6, 2.5e9) / G,
              0.37 / 1.27, 1e-12);
  EXPECT_NEAR(clean_cut_fracture_energy(0.5708, 6.063, 0.5, 1.27e-3, 20.5e6, 2.5e9) / G, 0.25,
              1e-12);
}
