// Energy release rate of a same-topology virtual crack extension by mesh morphing
// (ystar_internal.hpp): an independent global check of the front-integrated J of the domain
// integral, free of the mesh-to-mesh noise of the compliance fit (docs/fem-ystar.md).
#include "ccnbd/core/error.hpp"
#include "ccnbd/meshes/mesh_contract.hpp"
#include "model_impl.hpp"
#include "ystar_internal.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace ccnbd::fem
{
using namespace dealii;

namespace
{
/// q(X) of MorphSpec: q_r(distance from the polyline) times the tent combination inside the
/// polyline's span, 0 beyond its ends; *dir gets the advance direction at the nearest point.
double morph_q(const MorphSpec& sp, const Point<3>& X, Tensor<1, 3>* dir)
{
  double best_r = std::numeric_limits<double>::max(), qt = 0;
  for (std::size_t k = 0; k + 1 < sp.front.size(); ++k)
  {
    const Point<3>     A(sp.front[k][0], sp.front[k][1], sp.front[k][2]);
    const Point<3>     B(sp.front[k + 1][0], sp.front[k + 1][1], sp.front[k + 1][2]);
    const Tensor<1, 3> AB = B - A;
    const double       L2 = AB.norm_square();
    const double       t  = L2 > 0 ? ((X - A) * AB) / L2 : 0.0;
    const double       tc = std::clamp(t, 0.0, 1.0);
    const double       r  = X.distance(A + tc * AB);
    if (r < best_r)
    {
      best_r = r;
      // beyond the first or last point: outside the span (the domain integral's one-sided tents
      // at the ends reach 0 beyond the end point)
      const double eps     = 1e-8;
      const bool   outside = (k == 0 && t < -eps) || (k + 2 == sp.front.size() && t > 1 + eps);
      const double c0 = sp.weights.empty() ? 1.0 : sp.weights[k];
      const double c1 = sp.weights.empty() ? 1.0 : sp.weights[k + 1];
      qt              = outside ? 0.0 : (1 - tc) * c0 + tc * c1;
      if (!sp.directions.empty())
      {
        const auto&  d0 = sp.directions[k];
        const auto&  d1 = sp.directions[k + 1];
        Tensor<1, 3> d({(1 - tc) * d0[0] + tc * d1[0],
                        (1 - tc) * d0[1] + tc * d1[1],
                        (1 - tc) * d0[2] + tc * d1[2]});
        *dir = d; // linear, not normalised: the end directions are scaled (MorphSpec)
      }
    }
  }
  if (qt == 0)
    return 0.0;
  const Ring& R = sp.ring;
  return qt * (best_r <= R.r_in ? 1.0
                                : (best_r >= R.r_out ? 0.0
                                                     : (R.r_out - best_r) / (R.r_out - R.r_in)));
}
double polyline_distance(const std::vector<Vec3>& f, const Point<3>& X)
{
  double best = std::numeric_limits<double>::max();
  for (std::size_t k = 0; k + 1 < f.size(); ++k)
  {
    const Point<3>     A(f[k][0], f[k][1], f[k][2]);
    const Tensor<1, 3> AB = Point<3>(f[k + 1][0], f[k + 1][1], f[k + 1][2]) - A;
    const double       L2 = AB.norm_square();
    const double       t  = L2 > 0 ? std::clamp(((X - A) * AB) / L2, 0.0, 1.0) : 0.0;
    best                  = std::min(best, X.distance(A + t * AB));
  }
  return best;
}
} // namespace

MorphResult morph_energy_release(ElasticModel&        model,
                                 const Material&      m,
                                 const Load&          load,
                                 const SolverOptions& so,
                                 const MorphSpec&     sp)
{
  const auto t0 = std::chrono::steady_clock::now();
  if (sp.front.size() < 2)
    throw InputError("morph check: the front needs >= 2 points, got " +
                     std::to_string(sp.front.size()));
  if (!(sp.delta > 0) || !(sp.ring.r_out > sp.ring.r_in) || !(sp.ring.r_in >= 0))
    throw InputError("morph check: delta = " + std::to_string(sp.delta) + " m, ring [" +
                     std::to_string(sp.ring.r_in) + ", " + std::to_string(sp.ring.r_out) +
                     "] m (valid: delta > 0, 0 <= r_in < r_out)");
  auto& tria = model.impl().tria;
  // vertices on free surfaces keep q = 0 (the q_t rule of the domain integral)
  // and vertices on a symmetry plane move in it (a curved front's interpolated direction may
  // have a component across the plane near the front's end on it)
  std::vector<bool> on_free(tria.n_vertices(), false), on_sym_x(tria.n_vertices(), false),
    on_sym_z(tria.n_vertices(), false);
  std::vector<Tensor<1, 3>> free_normal(tria.n_vertices()); // of one free face at the vertex
  std::vector<bool> on_crack(tria.n_vertices(), false), on_ligament(tria.n_vertices(), false);
  for (const auto& cell : tria.active_cell_iterators())
    for (const auto f : cell->face_indices())
      if (cell->face(f)->at_boundary())
      {
        const auto b    = cell->face(f)->boundary_id();
        const bool free = std::find(sp.free_surface_ids.begin(),
                                    sp.free_surface_ids.end(),
                                    int(b)) != sp.free_surface_ids.end();
        for (unsigned int v = 0; v < cell->face(f)->n_vertices(); ++v)
        {
          const auto i = cell->face(f)->vertex_index(v);
          on_free[i]   = on_free[i] || free;
          if (free && sp.slide_on_free_surfaces)
          {
            const auto   fc = cell->face(f);
            Tensor<1, 3> nf = cross_product_3d(fc->vertex(1) - fc->vertex(0),
                                               fc->vertex(2) - fc->vertex(0));
            free_normal[i]  = nf / nf.norm();
          }
          on_sym_x[i]  = on_sym_x[i] || b == meshes::symmetry_x;
          on_sym_z[i]  = on_sym_z[i] || b == meshes::symmetry_z;
          on_crack[i]    = on_crack[i] || b == meshes::crack_face;
          on_ligament[i] = on_ligament[i] || b == meshes::ligament;
        }
      }
  if (!sp.directions.empty() && sp.directions.size() != sp.front.size())
    throw InputError("morph check: " + std::to_string(sp.directions.size()) + " directions for " +
                     std::to_string(sp.front.size()) + " front points");
  const Tensor<1, 3> d_fixed({sp.direction[0], sp.direction[1], sp.direction[2]});
  const std::vector<Point<3>> X0 = tria.get_vertices();
  std::vector<double>         q(X0.size(), 0.0);
  std::vector<Tensor<1, 3>>   dq(X0.size(), d_fixed);
  std::vector<bool>           used(X0.size(), false);
  MorphResult                 res;
  for (const auto& cell : tria.active_cell_iterators())
    for (unsigned int v = 0; v < cell->n_vertices(); ++v)
    {
      const unsigned int i = cell->vertex_index(v);
      if (used[i])
        continue;
      used[i] = true;
      q[i]    = on_free[i] && !sp.slide_on_free_surfaces ? 0.0 : morph_q(sp, X0[i], &dq[i]);
      if (on_free[i] && sp.slide_on_free_surfaces)
        dq[i] -= (dq[i] * free_normal[i]) * free_normal[i];
      if (q[i] > 0 && sp.edge_tangent && on_crack[i] && on_ligament[i] &&
          polyline_distance(sp.front, X0[i]) > 1e-9 * sp.ring.r_out)
      {
        const Vec3         e3 = sp.edge_tangent({X0[i][0], X0[i][1], X0[i][2]});
        const Tensor<1, 3> e({e3[0], e3[1], e3[2]});
        dq[i] = (dq[i] * e) * e; // a saw-cut edge vertex off the front slides along the edge
      }
      if (on_sym_x[i])
        dq[i][0] = 0;
      if (on_sym_z[i])
        dq[i][2] = 0;
      res.n_moved += q[i] > 0 ? 1 : 0;
    }
  const auto         place = [&](double shift)
  {
    std::vector<bool> done(X0.size(), false);
    for (const auto& cell : tria.active_cell_iterators())
      for (unsigned int v = 0; v < cell->n_vertices(); ++v)
      {
        const unsigned int i = cell->vertex_index(v);
        if (done[i])
          continue;
        done[i]          = true;
        cell->vertex(v) = X0[i] + shift * q[i] * dq[i];
      }
  };
  if (!sp.weights.empty() && sp.weights.size() != sp.front.size())
    throw InputError("morph check: " + std::to_string(sp.weights.size()) + " weights for " +
                     std::to_string(sp.front.size()) + " front points");
  // int q ds along the front = sum_i c_i w_i (tent integrals w_i = half the adjacent segments);
  // with directions, the area the polyline sweeps: per segment its length times the mean of its
  // two nodes' advance c d projected on the segment's in-plane normal (first order in delta)
  double       int_q = 0;
  const Tensor<1, 3> N({sp.plane_normal[0], sp.plane_normal[1], sp.plane_normal[2]});
  for (std::size_t k = 0; k + 1 < sp.front.size(); ++k)
  {
    const Tensor<1, 3> e({sp.front[k + 1][0] - sp.front[k][0],
                          sp.front[k + 1][1] - sp.front[k][1],
                          sp.front[k + 1][2] - sp.front[k][2]});
    const double       seg = e.norm();
    const double c0  = sp.weights.empty() ? 1.0 : sp.weights[k];
    const double c1  = sp.weights.empty() ? 1.0 : sp.weights[k + 1];
    if (sp.directions.empty())
    {
      int_q += 0.5 * seg * (c0 + c1);
      continue;
    }
    const auto&        a = sp.directions[k];
    const auto&        b = sp.directions[k + 1];
    const Tensor<1, 3> u({0.5 * (c0 * a[0] + c1 * b[0]),
                          0.5 * (c0 * a[1] + c1 * b[1]),
                          0.5 * (c0 * a[2] + c1 * b[2])});
    const Tensor<1, 3> n = cross_product_3d(e, N);
    int_q += std::abs(u * n); // |e x N| = seg for N normal to the segment
  }
  if (!(int_q > 0))
    throw InputError("morph check: the weights give int q ds = 0 (valid: some c_i > 0)");
  res.converged = true;
  if (!sp.central)
    res.U_minus = model.strain_energy(); // the solve at delta = 0 (this mesh, unmorphed)
  for (const double sgn : {+1.0, -1.0})
  {
    if (sgn < 0 && !sp.central)
      break;
    place(sgn * sp.delta);
    const auto& st = model.solve(m, load, so);
    res.iterations += st.iterations;
    res.converged = res.converged && st.converged;
    (sgn > 0 ? res.U_plus : res.U_minus) = model.strain_energy();
  }
  place(0.0);
  res.dA      = sp.delta * int_q;
  res.G       = (sp.half_space ? 2.0 : 1.0) * (res.U_plus - res.U_minus) /
          ((sp.central ? 2.0 : 1.0) * res.dA);
  res.t_total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return res;
}
} // namespace ccnbd::fem
