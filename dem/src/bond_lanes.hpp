// The parallel-bond law (ParallelBondLaw::compute_fast, laws.hpp: PairKinematics::of, then
// Eqs. 12-17) for W bonds at once, one bond per lane of a GCC vector type. Every lane performs
// the same IEEE operations in the same order as the scalar law (the engine is built with
// -ffp-contract=off, so no multiply-add is fused), and +, -, *, / and sqrt are correctly
// rounded, so each lane gives the scalar law's bits (tests/dem/test_bonds.cpp,
// BondLanes.GiveTheScalarLawsBits). The branches of rotate_into_plane() and of the strength
// check become per-lane selects. W is 8 with AVX-512, 4 with AVX, 2 otherwise.
#pragma once

#include "ccnbd/dem/laws.hpp"

#include <cstdint>
#include <cstring>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

namespace ccnbd::dem::lanes
{
#if defined(__AVX512F__)
constexpr int W = 8;
#elif defined(__AVX__)
constexpr int W = 4;
#else
constexpr int W = 2;
#endif

using vd = double __attribute__((vector_size(8 * W)));       ///< W doubles
using vm = std::int64_t __attribute__((vector_size(8 * W))); ///< W lane masks (0 or -1)

inline vd vsqrt(vd x)
{
#if defined(__AVX512F__)
  return reinterpret_cast<vd>(_mm512_sqrt_pd(reinterpret_cast<__m512d>(x)));
#elif defined(__AVX__)
  return reinterpret_cast<vd>(_mm256_sqrt_pd(reinterpret_cast<__m256d>(x)));
#elif defined(__SSE2__)
  return reinterpret_cast<vd>(_mm_sqrt_pd(reinterpret_cast<__m128d>(x)));
#else
  vd r;
  for (int l = 0; l < W; ++l)
    r[l] = __builtin_sqrt(x[l]);
  return r;
#endif
}

/// |x| by clearing the sign bit (std::fabs exactly, -0 included).
inline vd vabs(vd x)
{
  return reinterpret_cast<vd>(reinterpret_cast<vm>(x) & INT64_MAX);
}

struct V3
{
  vd x, y, z;
};
// Each as its Vec3 twin in vec3.hpp, operand for operand.
inline V3 operator+(const V3& a, const V3& b)
{
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
inline V3 operator-(const V3& a, const V3& b)
{
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
inline V3 operator-(const V3& a)
{
  return {-a.x, -a.y, -a.z};
}
inline V3 operator*(vd s, const V3& a)
{
  return {a.x * s, a.y * s, a.z * s};
}
inline vd dot(const V3& a, const V3& b)
{
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
inline V3 cross(const V3& a, const V3& b)
{
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

/// rotate_into_plane() of laws.hpp with its two branches as selects.
inline V3 rotate_into_plane(const V3& v, const V3& n)
{
  const vd len2 = dot(v, v);
  const V3 t    = v - dot(v, n) * n;
  const vd tl   = dot(t, t);
  const vd s    = vsqrt(len2 / tl); // inf or NaN in the lanes that the selects drop
  const vm keep = len2 == 0.0, scale = tl > 0.0;
  const vd zero{};
  return {keep ? v.x : (scale ? t.x * s : zero),
          keep ? v.y : (scale ? t.y * s : zero),
          keep ? v.z : (scale ? t.z * s : zero)};
}

/// The inputs of W bonds: the two particles' state and the bond's constants and history.
struct BondInput
{
  V3 xi, xj, vi, vj, wi, wj;
  vd ri, rj;
  vd L0, knA, ksA, knI, ksJ, inv_knA, inv_ksA, inv_knI, inv_ksJ, invA, R_I, R_J, inv_sigma_c, tau_c,
      tan_phi;
  vd fn, mt;
  V3 fs, mb;
};

/// The results: the updated history (fn, fs, mt, mb), the PairForce fields and the mode mask.
struct BondOutput
{
  vd fn, mt;
  V3 fs, mb;
  V3 f_j, m_i, m_j;
  vd energy, breaking;
  vm tensile; ///< -1 where the mode is 1 (tensile), 0 where it is 2 (shear)
};

/// PairKinematics::of and ParallelBondLaw::compute_fast, statement for statement.
inline BondOutput bond_law(const BondInput& in, double dt)
{
  // PairKinematics::of
  const V3 dx      = in.xj - in.xi;
  const vd d       = vsqrt(dot(dx, dx));
  const V3 n       = (1.0 / d) * dx;
  const vd overlap = in.ri + in.rj - d;
  const V3 ci      = (in.ri - 0.5 * overlap) * n;
  const V3 cj      = ci - dx;
  const V3 vr      = (in.vj + cross(in.wj, cj)) - (in.vi + cross(in.wi, ci));
  const vd vdt     = vd{} + dt;
  const V3 du      = vdt * (vr - dot(vr, n) * n);
  const V3 dth     = vdt * (in.wj - in.wi);
  // ParallelBondLaw::compute_fast
  BondOutput o;
  o.fn         = in.knA * (d - in.L0);
  o.fs         = rotate_into_plane(in.fs, n) - in.ksA * du;
  const vd dtw = dot(dth, n);
  const V3 dtb = dth - dtw * n;
  o.mt         = in.mt - in.ksJ * dtw;
  o.mb         = rotate_into_plane(in.mb, n) - in.knI * dtb;
  o.f_j        = (-o.fn) * n + o.fs;
  const V3 m   = o.mt * n + o.mb;
  o.m_j        = cross(cj, o.f_j) + m;
  o.m_i        = cross(ci, -o.f_j) - m;
  const vd fs2 = dot(o.fs, o.fs), mb2 = dot(o.mb, o.mb);
  o.energy       = 0.5 * (o.fn * o.fn * in.inv_knA + fs2 * in.inv_ksA + o.mt * o.mt * in.inv_ksJ +
                    mb2 * in.inv_knI);
  const vd sigma = o.fn * in.invA + vsqrt(mb2) * in.R_I;
  const vd tau   = vsqrt(fs2) * in.invA + vabs(o.mt) * in.R_J;
  const vd comp  = (-o.fn) * in.invA;
  const vd zero{};
  const vd tau_s = in.tau_c + (comp > 0.0 ? comp : zero) * in.tan_phi;
  const vd bt = sigma * in.inv_sigma_c, bs = tau / tau_s;
  o.breaking = bs > bt ? bs : bt;
  o.tensile  = bt >= bs;
  return o;
}

inline void put(V3& v, int l, const Vec3& x)
{
  v.x[l] = x.x;
  v.y[l] = x.y;
  v.z[l] = x.z;
}
inline Vec3 get(const V3& v, int l)
{
  return {v.x[l], v.y[l], v.z[l]};
}

/// All lanes of `in` take the constants of tile t: one vector load per stored property, then
/// the derived constants as BondConstants::of() computes them, operand for operand.
inline void load_constants(BondInput& in, const BondConstantArrays& c, long t)
{
  vd R, kn, ks, sigma_c;
  std::memcpy(&R, c.field(t, 0), sizeof(vd));
  std::memcpy(&in.L0, c.field(t, 1), sizeof(vd));
  std::memcpy(&kn, c.field(t, 2), sizeof(vd));
  std::memcpy(&ks, c.field(t, 3), sizeof(vd));
  std::memcpy(&sigma_c, c.field(t, 4), sizeof(vd));
  std::memcpy(&in.tau_c, c.field(t, 5), sizeof(vd));
  std::memcpy(&in.tan_phi, c.field(t, 6), sizeof(vd));
  const vd A     = M_PI * R * R;                // BondProperties::area()
  const vd I     = 0.25 * M_PI * R * R * R * R; // inertia()
  const vd J     = 0.5 * M_PI * R * R * R * R;  // polar()
  in.knA         = kn * A;
  in.ksA         = ks * A;
  in.knI         = kn * I;
  in.ksJ         = ks * J;
  in.inv_knA     = 1.0 / in.knA;
  in.inv_ksA     = 1.0 / in.ksA;
  in.inv_knI     = 1.0 / in.knI;
  in.inv_ksJ     = 1.0 / in.ksJ;
  in.invA        = 1.0 / A;
  in.R_I         = R / I;
  in.R_J         = R / J;
  in.inv_sigma_c = 1.0 / sigma_c;
}

/// Lane l of `in` takes a pair's particles (i, j) and the bond's force state.
inline void put_pair(BondInput&        in,
                     int               l,
                     const Vec3&       xi,
                     const Vec3&       xj,
                     double            ri,
                     double            rj,
                     const Vec3&       vi,
                     const Vec3&       vj,
                     const Vec3&       wi,
                     const Vec3&       wj,
                     const BondForces& s)
{
  put(in.xi, l, xi);
  put(in.xj, l, xj);
  put(in.vi, l, vi);
  put(in.vj, l, vj);
  put(in.wi, l, wi);
  put(in.wj, l, wj);
  in.ri[l] = ri;
  in.rj[l] = rj;
  in.fn[l] = s.fn;
  in.mt[l] = s.mt;
  put(in.fs, l, s.fs);
  put(in.mb, l, s.mb);
}

/// Lane l's updated force state and its PairForce (as compute_fast() returns them).
inline BondForces state(const BondOutput& o, int l)
{
  return {o.fn[l], get(o.fs, l), o.mt[l], get(o.mb, l)};
}
inline PairForce force(const BondOutput& o, int l)
{
  PairForce f;
  f.f_j      = get(o.f_j, l);
  f.m_i      = get(o.m_i, l);
  f.m_j      = get(o.m_j, l);
  f.energy   = o.energy[l];
  f.breaking = o.breaking[l];
  f.mode     = o.tensile[l] ? 1 : 2;
  return f;
}
} // namespace ccnbd::dem::lanes
