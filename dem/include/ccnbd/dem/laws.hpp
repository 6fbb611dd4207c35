// Interaction laws: one small class per law, each with the same few methods. A law computes the
// force on particle j (the force on i is its opposite), the moments on i and j, the stored
// strain energy and, for bonds, a breaking index (>= 1: the bond breaks). It updates only the
// history it is given; applying forces and handling breaks are separate steps (simulation.cpp).
// Equations and sign conventions: docs/dem-model.md.
#pragma once

#include "ccnbd/dem/vec3.hpp"

#include <cmath>
#include <vector>

namespace ccnbd::dem
{
/// Relative kinematics of a pair (i, j) at the contact point, docs/dem-model.md Eq. (1)-(3).
struct PairKinematics
{
  Vec3   n;        ///< unit normal from i to j
  double d = 0;    ///< centre distance [m]
  double overlap;  ///< r_i + r_j - d [m]
  Vec3   ci, cj;   ///< contact point minus centre of i, of j [m]
  Vec3   du_shear; ///< tangential relative displacement increment of j w.r.t. i [m]
  Vec3   dtheta;   ///< relative rotation increment (omega_j - omega_i) dt [rad]

  static PairKinematics of(const Vec3& xi,
                           const Vec3& xj,
                           double      ri,
                           double      rj,
                           const Vec3& vi,
                           const Vec3& vj,
                           const Vec3& wi,
                           const Vec3& wj,
                           double      dt)
  {
    PairKinematics k;
    const Vec3     dx = xj - xi;
    k.d               = norm(dx);
    k.n               = (1.0 / k.d) * dx;
    k.overlap         = ri + rj - k.d;
    k.ci              = (ri - 0.5 * k.overlap) * k.n;
    k.cj              = k.ci - dx;
    const Vec3 vr     = (vj + cross(wj, k.cj)) - (vi + cross(wi, k.ci));
    k.du_shear        = dt * (vr - dot(vr, k.n) * k.n);
    k.dtheta          = dt * (wj - wi);
    return k;
  }
};

/// Result of one law evaluation for one pair.
struct PairForce
{
  Vec3   f_j;          ///< force on j [N]; on i: -f_j
  Vec3   m_i, m_j;     ///< moments on i and j [N m]
  double energy   = 0; ///< stored strain energy [J]
  double slip     = 0; ///< frictional work of this step [J]
  double breaking = 0; ///< max(sigma/sigma_c, tau/tau_c) for bonds
  int    mode     = 0; ///< 1 tensile, 2 shear (the larger ratio)
};

/// Keeps a history vector in the current tangent plane with its length (rigid rotation of the
/// contact frame, docs/dem-model.md Eq. 6).
inline Vec3 rotate_into_plane(const Vec3& v, const Vec3& n)
{
  const double len2 = norm2(v);
  if (len2 == 0)
    return v;
  Vec3         t  = v - dot(v, n) * n;
  const double tl = norm2(t);
  return tl > 0 ? std::sqrt(len2 / tl) * t : Vec3{};
}

/// Linear contact with Coulomb friction (docs/dem-model.md Sect. 3, Eqs. 7-10).
class LinearContactLaw
{
public:
  LinearContactLaw() = default;
  LinearContactLaw(double youngs_modulus, double kn_over_ks, double friction)
      : E_(youngs_modulus), ratio_(kn_over_ks), mu_(friction)
  {
  }

  /// Normal stiffness of a pair, kn = E pi rmin^2 / (r_i + r_j) [N/m] (Eq. 7).
  double kn(double ri, double rj) const
  {
    const double rm = std::fmin(ri, rj);
    return E_ * M_PI * rm * rm / (ri + rj);
  }
  double ks(double ri, double rj) const { return kn(ri, rj) / ratio_; }
  double friction() const { return mu_; }

  /// Updates the shear history `fs` and returns the pair force; zero when not touching.
  PairForce compute(const PairKinematics& k, double ri, double rj, Vec3& fs) const
  {
    const double kn = this->kn(ri, rj);
    return linear_spring(k, kn, kn / ratio_, mu_, fs);
  }

  /// The linear spring with Coulomb slider for given stiffnesses (Eqs. 8-10).
  static PairForce linear_spring(const PairKinematics& k, double kn, double ks, double mu, Vec3& fs)
  {
    PairForce out;
    if (k.overlap <= 0)
    {
      fs = Vec3{};
      return out;
    }
    const double fn    = kn * k.overlap;
    Vec3         trial = rotate_into_plane(fs, k.n) - ks * k.du_shear;
    const double t2 = norm2(trial), lim = mu * fn;
    if (t2 > lim * lim)
    {
      const double t = std::sqrt(t2);
      fs             = (lim / t) * trial;
      out.slip       = lim * (t - lim) / ks; // Eq. 10: the slider's force times its slip
    }
    else
      fs = trial;
    out.f_j    = fn * k.n + fs;
    out.m_j    = cross(k.cj, out.f_j);
    out.m_i    = cross(k.ci, -out.f_j);
    out.energy = 0.5 * (fn * fn / kn + norm2(fs) / ks); // Eq. 5-1 of the paper
    return out;
  }

private:
  double E_ = 0, ratio_ = 1, mu_ = 0;
};

/// Contact of a particle with a rigid platen: the same spring with the platen as a body of
/// infinite radius, kn = f_p E pi r (Eq. 18; f_p softens or stiffens the platen contact).
class PlatenContactLaw
{
public:
  PlatenContactLaw() = default;
  PlatenContactLaw(double youngs_modulus, double kn_over_ks, double friction, double factor)
      : E_(youngs_modulus), ratio_(kn_over_ks), mu_(friction), factor_(factor)
  {
  }
  double kn(double r) const { return factor_ * E_ * M_PI * r; }
  double ks(double r) const { return kn(r) / ratio_; }

  PairForce compute(const PairKinematics& k, double r, Vec3& fs) const
  {
    return LinearContactLaw::linear_spring(k, kn(r), ks(r), mu_, fs);
  }

private:
  double E_ = 0, ratio_ = 1, mu_ = 0, factor_ = 1;
};

/// Bond geometry and strength, fixed when the bond is made.
struct BondProperties
{
  double radius  = 0;            ///< R_b [m]
  double length0 = 0;            ///< centre distance at bonding [m]
  double kn = 0, ks = 0;         ///< stiffness per unit area [Pa/m]
  double sigma_c = 0, tau_c = 0; ///< strengths [Pa]
  double tan_phi = 0;            ///< tan of the bond friction angle (Eq. 16a; 0: Table 2)

  double area() const { return M_PI * radius * radius; }
  double inertia() const { return 0.25 * M_PI * radius * radius * radius * radius; }
  double polar() const { return 0.5 * M_PI * radius * radius * radius * radius; }
};

/// Force state of a bond (the history the bond law updates).
struct BondForces
{
  double fn = 0; ///< normal force, tension positive [N]
  Vec3   fs;     ///< shear force on j [N]
  double mt = 0; ///< twisting moment on j [N m]
  Vec3   mb;     ///< bending moment on j [N m]
};

/// The constants of a bond that the time loop needs, with the reciprocals precomputed so that
/// the fast path (ParallelBondLaw::compute_fast) has no division.
struct BondConstants
{
  double L0 = 0;                         ///< centre distance at bonding [m]
  double knA = 0, ksA = 0;               ///< kn_bar A, ks_bar A [N/m]
  double knI = 0, ksJ = 0;               ///< kn_bar I, ks_bar J [N m]
  double inv_knA = 0, inv_ksA = 0;       ///< their reciprocals
  double inv_knI = 0, inv_ksJ = 0;
  double invA = 0, R_I = 0, R_J = 0;     ///< 1/A, R_b/I, R_b/J
  double inv_sigma_c = 0;                ///< 1/tensile strength
  double tau_c = 0, tan_phi = 0;         ///< shear strength, tan of the friction angle

  static BondConstants of(const BondProperties& p)
  {
    BondConstants c;
    const double  A = p.area(), I = p.inertia(), J = p.polar();
    c.L0          = p.length0;
    c.knA         = p.kn * A;
    c.ksA         = p.ks * A;
    c.knI         = p.kn * I;
    c.ksJ         = p.ks * J;
    c.inv_knA     = 1.0 / c.knA;
    c.inv_ksA     = 1.0 / c.ksA;
    c.inv_knI     = 1.0 / c.knI;
    c.inv_ksJ     = 1.0 / c.ksJ;
    c.invA        = 1.0 / A;
    c.R_I         = p.radius / I;
    c.R_J         = p.radius / J;
    c.inv_sigma_c = 1.0 / p.sigma_c;
    c.tau_c       = p.tau_c;
    c.tan_phi     = p.tan_phi;
    return c;
  }
};

/// The properties of many bonds in tiles of `width` bonds (dem/src/bond_lanes.hpp): tile t holds
/// each field of its bonds side by side, field after field (kFields x width doubles in a row), so
/// that the time loop loads one field of a tile as one vector from one stream of memory (16
/// separate arrays at the same page offset overran the first-level cache's ways). The fields are
/// BondProperties', in its order: the lanes derive BondConstants from them as BondConstants::of()
/// does (8 divisions a tile cost less than 64 more bytes a bond read from memory each step). The
/// lanes past the last bond hold ones (finite constants; they store nothing). at(k) gives one
/// bond's constants, set(k) sets its properties.
struct BondConstantArrays
{
  static constexpr int kFields = 7;
  std::vector<double>  data;
  int                  width = 1;

  void resize(std::size_t n, int lanes)
  {
    width = lanes;
    data.assign((n + width - 1) / width * kFields * width, 1.0);
  }
  /// The first of `width` values of field f (0..kFields-1) in tile t.
  const double* field(std::size_t t, int f) const { return &data[(t * kFields + f) * width]; }
  void          set(std::size_t k, const BondProperties& p)
  {
    const double v[kFields] = {p.radius, p.length0, p.kn, p.ks, p.sigma_c, p.tau_c, p.tan_phi};
    for (int f = 0; f < kFields; ++f)
      data[((k / width) * kFields + f) * width + k % width] = v[f];
  }
  BondProperties properties(std::size_t k) const
  {
    double v[kFields];
    for (int f = 0; f < kFields; ++f)
      v[f] = field(k / width, f)[k % width];
    return {v[0], v[1], v[2], v[3], v[4], v[5], v[6]};
  }
  BondConstants at(std::size_t k) const { return BondConstants::of(properties(k)); }
};

/// Parallel bond of Potyondy & Cundall (2004), docs/dem-model.md Sect. 4, Eqs. 11-17.
class ParallelBondLaw
{
public:
  /// kn_bar = E_b / L0 with L0 = r_i + r_j, ks_bar = kn_bar / ratio (Eq. 11).
  static BondProperties make(double ri,
                             double rj,
                             double distance,
                             double modulus,
                             double kn_over_ks,
                             double radius_multiplier,
                             double sigma_c,
                             double tau_c)
  {
    BondProperties p;
    p.radius  = radius_multiplier * std::fmin(ri, rj);
    p.length0 = distance;
    p.kn      = modulus / (ri + rj);
    p.ks      = p.kn / kn_over_ks;
    p.sigma_c = sigma_c;
    p.tau_c   = tau_c;
    return p;
  }

  /// Stored strain energy (Eq. 17, the paper's Eq. 5-2 with the twisting term).
  static double energy(const BondProperties& p, const BondForces& s)
  {
    const double A = p.area(), I = p.inertia(), J = p.polar();
    return 0.5 * (s.fn * s.fn / (p.kn * A) + norm2(s.fs) / (p.ks * A) + s.mt * s.mt / (p.ks * J) +
                  norm2(s.mb) / (p.kn * I));
  }

  /// Updates the force state `s` for the kinematics `k` and returns forces, energy and the
  /// breaking index (Eqs. 12-16).
  static PairForce compute(const PairKinematics& k, const BondProperties& p, BondForces& s)
  {
    const double A = p.area(), I = p.inertia(), J = p.polar();
    s.fn             = p.kn * A * (k.d - p.length0);                         // Eq. 12 (total)
    s.fs             = rotate_into_plane(s.fs, k.n) - p.ks * A * k.du_shear; // Eq. 13
    const double dtw = dot(k.dtheta, k.n);
    const Vec3   dtb = k.dtheta - dtw * k.n;
    s.mt             = s.mt - p.ks * J * dtw;                         // Eq. 14
    s.mb             = rotate_into_plane(s.mb, k.n) - p.kn * I * dtb; // Eq. 14
    PairForce out;
    out.f_j            = -s.fn * k.n + s.fs;
    const Vec3 m       = s.mt * k.n + s.mb;
    out.m_j            = cross(k.cj, out.f_j) + m;
    out.m_i            = cross(k.ci, -out.f_j) - m;
    out.energy         = energy(p, s);
    const double sigma = s.fn / A + norm(s.mb) * p.radius / I; // Eq. 15
    const double tau   = norm(s.fs) / A + std::fabs(s.mt) * p.radius / J;
    const double tau_s = p.tau_c + std::fmax(0.0, -s.fn / A) * p.tan_phi; // Eq. 16a
    const double bt = sigma / p.sigma_c, bs = tau / tau_s;
    out.breaking = std::fmax(bt, bs);
    out.mode     = bt >= bs ? 1 : 2;
    return out;
  }

  /// The same law (Eqs. 12-17) with precomputed constants: the time loop's fast path, equal to
  /// compute() to rounding (tests/dem/test_bonds.cpp).
  static PairForce compute_fast(const PairKinematics& k, const BondConstants& c, BondForces& s)
  {
    s.fn             = c.knA * (k.d - c.L0);                         // Eq. 12 (total)
    s.fs             = rotate_into_plane(s.fs, k.n) - c.ksA * k.du_shear; // Eq. 13
    const double dtw = dot(k.dtheta, k.n);
    const Vec3   dtb = k.dtheta - dtw * k.n;
    s.mt             = s.mt - c.ksJ * dtw;                         // Eq. 14
    s.mb             = rotate_into_plane(s.mb, k.n) - c.knI * dtb; // Eq. 14
    PairForce out;
    out.f_j            = -s.fn * k.n + s.fs;
    const Vec3 m       = s.mt * k.n + s.mb;
    out.m_j            = cross(k.cj, out.f_j) + m;
    out.m_i            = cross(k.ci, -out.f_j) - m;
    const double fs2   = norm2(s.fs), mb2 = norm2(s.mb);
    out.energy         = 0.5 * (s.fn * s.fn * c.inv_knA + fs2 * c.inv_ksA +
                        s.mt * s.mt * c.inv_ksJ + mb2 * c.inv_knI); // Eq. 17
    const double sigma = s.fn * c.invA + std::sqrt(mb2) * c.R_I;      // Eq. 15
    const double tau   = std::sqrt(fs2) * c.invA + std::fabs(s.mt) * c.R_J;
    // std::fmax written as a > b ? a : b (one maxsd instead of a libm call; the same value for
    // numbers; a NaN index stays NaN and breaks the bond, and the energy check stops the run).
    const double comp  = -s.fn * c.invA;
    const double tau_s = c.tau_c + (comp > 0.0 ? comp : 0.0) * c.tan_phi; // Eq. 16a
    const double bt = sigma * c.inv_sigma_c, bs = tau / tau_s;
    out.breaking = bs > bt ? bs : bt;
    out.mode     = bt >= bs ? 1 : 2;
    return out;
  }
};
/// One bond's inputs to compute_fast_in_lanes(): both particles, the constants, the state.
struct BondLaneCase
{
  Vec3           xi, xj, vi, vj, wi, wj;
  double         ri = 0, rj = 0;
  BondProperties p;
  BondForces     s;
};

/// The time loop's bond law on SIMD lanes (dem/src/bond_lanes.hpp, bond_lane_width() bonds at
/// a time, compiled with the engine's flags): PairKinematics::of with time step dt, then
/// ParallelBondLaw::compute_fast, for every case; updates each case's s. It must give the bits
/// of the scalar law (tests/dem/test_bonds.cpp).
std::vector<PairForce> compute_fast_in_lanes(std::vector<BondLaneCase>& cases, double dt);
int                    bond_lane_width();
} // namespace ccnbd::dem
