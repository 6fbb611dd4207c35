// 3D domain integrals J(s) and K_I(s) along a crack front (domain_integral.hpp). Algorithm of
// MOOSE (CrackFrontDefinition, DomainIntegralQFunction, JIntegral, InteractionIntegral), as
// summarised in ../shared/notes/fem-methods.md section 2; formulas in the header.
#include "ccnbd/fem/domain_integral.hpp"

#include "ccnbd/core/error.hpp"
#include "ccnbd/meshes/mesh_contract.hpp"
#include "model_impl.hpp"

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/fe/fe_values.h>

#include <algorithm>
#include <chrono>
#include <cmath>

namespace ccnbd::fem
{
using namespace dealii;

// Williams' near-tip field, mode I, plane strain (Anderson, Fracture Mechanics, 3rd ed., Table
// 2.1 and 2.2): u = K/(2 mu) sqrt(r/(2 pi)) f(theta), sigma = K/sqrt(2 pi r) g(theta).
WilliamsField williams_mode_I(double x1, double x2, double mu, double nu)
{
  WilliamsField w;
  const double  r = std::hypot(x1, x2), th = std::atan2(x2, x1);
  const double  kappa = 3.0 - 4.0 * nu;
  const double  c = std::cos(0.5 * th), s = std::sin(0.5 * th);
  const double  C  = 1.0 / (2.0 * mu * std::sqrt(2.0 * M_PI));
  const double  sr = std::sqrt(r);
  const double  f1 = c * (kappa - 1 + 2 * s * s), f2 = s * (kappa + 1 - 2 * c * c);
  const double  f1p  = -0.5 * s * (kappa - 1 + 2 * s * s) + c * std::sin(th);
  const double  f2p  = 0.5 * c * (kappa + 1 - 2 * c * c) + s * std::sin(th);
  w.u[0]             = C * sr * f1;
  w.u[1]             = C * sr * f2;
  const double dr[2] = {C * f1 / (2 * sr), C * f2 / (2 * sr)};
  const double dt[2] = {C * sr * f1p, C * sr * f2p};
  const double ct = std::cos(th), st = std::sin(th);
  for (int i = 0; i < 2; ++i)
  {
    w.du[i][0] = ct * dr[i] - st / r * dt[i];
    w.du[i][1] = st * dr[i] + ct / r * dt[i];
  }
  const double g  = 1.0 / std::sqrt(2.0 * M_PI * r);
  const double s3 = std::sin(1.5 * th), c3 = std::cos(1.5 * th);
  w.sigma[0][0] = g * c * (1 - s * s3);
  w.sigma[1][1] = g * c * (1 + s * s3);
  w.sigma[0][1] = w.sigma[1][0] = g * c * s * c3;
  w.sigma[2][2]                 = nu * (w.sigma[0][0] + w.sigma[1][1]);
  return w;
}

std::vector<Ring> default_rings(double c, int n)
{
  std::vector<Ring> r;
  for (int k = 1; k <= n; ++k)
    r.push_back({(k + 1) * c / 3.0, (k + 1) * c});
  return r;
}

std::vector<Vec3> resample_polyline(const std::vector<Vec3>& p, int n)
{
  if (p.size() < 2 || n < 2)
    throw InputError("front polyline: need >= 2 points and n >= 2, got " +
                     std::to_string(p.size()) + " points, n = " + std::to_string(n));
  std::vector<double> s(p.size(), 0.0);
  for (std::size_t i = 1; i < p.size(); ++i)
    s[i] = s[i - 1] +
           std::sqrt(std::pow(p[i][0] - p[i - 1][0], 2) + std::pow(p[i][1] - p[i - 1][1], 2) +
                     std::pow(p[i][2] - p[i - 1][2], 2));
  std::vector<Vec3> out;
  std::size_t       j = 1;
  for (int k = 0; k < n; ++k)
  {
    const double sk = s.back() * k / (n - 1.0);
    while (j + 1 < p.size() && s[j] < sk)
      ++j;
    const double w =
        s[j] > s[j - 1] ? std::clamp((sk - s[j - 1]) / (s[j] - s[j - 1]), 0.0, 1.0) : 0.0;
    out.push_back({p[j - 1][0] + w * (p[j][0] - p[j - 1][0]),
                   p[j - 1][1] + w * (p[j][1] - p[j - 1][1]),
                   p[j - 1][2] + w * (p[j][2] - p[j - 1][2])});
  }
  out.front() = p.front();
  out.back()  = p.back();
  return out;
}

int front_point_count(double L, double h)
{
  return std::max(2, int(std::floor(L / (3.0 * h))) + 1);
}

namespace
{
Tensor<1, 3> vec(const Vec3& v)
{
  return Tensor<1, 3>({v[0], v[1], v[2]});
}

std::vector<double> allreduce(std::vector<double> v, MPI_Op op, MPI_Comm comm)
{
  MPI_Allreduce(MPI_IN_PLACE, v.data(), int(v.size()), MPI_DOUBLE, op, comm);
  return v;
}

struct FrontFrame
{
  Point<3>     P;
  Tensor<1, 3> t, n, d;
  double       L_back = 0, L_fwd = 0, reach = 0;
};
} // namespace

FrontResult domain_integrals(const ElasticModel& model, const Material& m, const FrontOptions& o)
{
  const auto  t_start = std::chrono::steady_clock::now();
  const auto& dm      = model.impl();
  if (!dm.solved)
    throw std::logic_error("fem: domain_integrals() before solve()");
  const std::size_t np = o.points.size(), nr = o.rings.size();
  if (np < 2)
    throw InputError("domain integral: the front needs >= 2 points, got " + std::to_string(np));
  if (nr < 1)
    throw InputError("domain integral: no rings given");
  double r_max = 0;
  for (const auto& r : o.rings)
  {
    if (!(r.r_in >= 0 && r.r_out > r.r_in))
      throw InputError("domain integral: ring r_in = " + std::to_string(r.r_in) +
                       " m, r_out = " + std::to_string(r.r_out) + " m (valid: 0 <= r_in < r_out)");
    r_max = std::max(r_max, r.r_out);
  }
  const double lambda = m.E * m.nu / ((1 + m.nu) * (1 - 2 * m.nu));
  const double mu     = m.E / (2 * (1 + m.nu));
  const double Ep     = m.plane_strain_modulus();
  const double factor = o.half_space ? 2.0 : 1.0;

  // ---- front geometry (CrackFrontDefinition::updateCrackFrontGeometry)
  std::vector<FrontFrame> fr(np);
  FrontResult             res;
  res.points.resize(np);
  for (std::size_t i = 0; i < np; ++i)
  {
    fr[i].P = Point<3>(o.points[i][0], o.points[i][1], o.points[i][2]);
    Tensor<1, 3> back, fwd;
    if (i > 0)
      back = fr[i].P - Point<3>(o.points[i - 1][0], o.points[i - 1][1], o.points[i - 1][2]);
    if (i + 1 < np)
      fwd = Point<3>(o.points[i + 1][0], o.points[i + 1][1], o.points[i + 1][2]) - fr[i].P;
    fr[i].L_back    = back.norm();
    fr[i].L_fwd     = fwd.norm();
    fr[i].t         = (back + fwd) / (back + fwd).norm();
    res.points[i].x = o.points[i];
  }
  // which points lie on which surfaces
  const double        tol = 1e-6 * r_max;
  std::vector<double> on_free(np, 0.0), sym_x(np, 0.0), sym_z(np, 0.0);
  const auto          is_free = [&](types::boundary_id b)
  {
    return std::find(o.free_surface_ids.begin(), o.free_surface_ids.end(), int(b)) !=
           o.free_surface_ids.end();
  };
  for (const auto& cell : dm.tria.active_cell_iterators())
    if (cell->is_locally_owned())
      for (const auto f : cell->face_indices())
        if (cell->face(f)->at_boundary())
        {
          const auto b = cell->face(f)->boundary_id();
          for (std::size_t i = 0; i < np; ++i)
            for (unsigned int v = 0; v < cell->face(f)->n_vertices(); ++v)
              if (cell->face(f)->vertex(v).distance(fr[i].P) < tol)
              {
                on_free[i] = std::max(on_free[i], is_free(b) ? 1.0 : 0.0);
                sym_x[i]   = std::max(sym_x[i], b == meshes::symmetry_x ? 1.0 : 0.0);
                sym_z[i]   = std::max(sym_z[i], b == meshes::symmetry_z ? 1.0 : 0.0);
              }
        }
  on_free = allreduce(on_free, MPI_MAX, dm.comm);
  sym_x   = allreduce(sym_x, MPI_MAX, dm.comm);
  sym_z   = allreduce(sym_z, MPI_MAX, dm.comm);
  for (std::size_t i = 0; i < np; ++i)
  {
    // by symmetry the front meets a symmetry plane at a right angle: there t is the plane normal
    const bool end = i == 0 || i + 1 == np;
    if (end && (sym_x[i] > 0) != (sym_z[i] > 0))
    {
      const Tensor<1, 3> e = sym_x[i] > 0 ? Tensor<1, 3>({1., 0., 0.}) : Tensor<1, 3>({0., 0., 1.});
      fr[i].t              = (fr[i].t * e >= 0 ? 1.0 : -1.0) * e;
    }
    res.points[i].on_free_surface = on_free[i] > 0;
    res.points[i].end_point       = end && sym_x[i] == 0 && sym_z[i] == 0;
    Tensor<1, 3> n                = vec(o.normal);
    n -= (n * fr[i].t) * fr[i].t;
    fr[i].n = n / n.norm();
    fr[i].d = cross_product_3d(fr[i].t, fr[i].n);
    fr[i].reach =
        std::sqrt(r_max * r_max + std::pow(std::max(fr[i].L_back, fr[i].L_fwd), 2)) * 1.000001;
    res.points[i].s      = (i ? res.points[i - 1].s + fr[i].L_back : 0.0);
    res.points[i].weight = 0.5 * (fr[i].L_back + fr[i].L_fwd);
    if (!(res.points[i].weight > 0))
      throw InputError("domain integral: front point " + std::to_string(i) +
                       " repeats its neighbour");
  }
  res.length = res.points.back().s;

  // ---- advance direction: away from the crack faces
  std::vector<double> side(np, 0.0);
  for (const auto& cell : dm.tria.active_cell_iterators())
    if (cell->is_locally_owned())
      for (const auto f : cell->face_indices())
        if (cell->face(f)->at_boundary() && cell->face(f)->boundary_id() == meshes::crack_face)
        {
          const auto c = cell->face(f)->center();
          for (std::size_t i = 0; i < np; ++i)
            if (c.distance(fr[i].P) < 2 * r_max)
              side[i] += (c - fr[i].P) * fr[i].d;
        }
  side = allreduce(side, MPI_SUM, dm.comm);
  for (std::size_t i = 0; i < np; ++i)
  {
    if (side[i] > 0)
      fr[i].d = -fr[i].d;
    res.points[i].d = {fr[i].d[0], fr[i].d[1], fr[i].d[2]};
  }

  // ---- does the support of q (radius r_max around the tangent line, within the tent) contain
  // a face of the load patch or of the notch walls?
  std::vector<double> load_hit(np, 0.0), kerf_hit(np, 0.0);
  for (const auto& cell : dm.tria.active_cell_iterators())
    if (cell->is_locally_owned())
      for (const auto f : cell->face_indices())
      {
        if (!cell->face(f)->at_boundary())
          continue;
        const auto b = cell->face(f)->boundary_id();
        if (b != meshes::load_patch && b != meshes::kerf_wall)
          continue;
        for (unsigned int v = 0; v < cell->face(f)->n_vertices(); ++v)
          for (std::size_t i = 0; i < np; ++i)
          {
            const Tensor<1, 3> X  = cell->face(f)->vertex(v) - fr[i].P;
            const double       sx = X * fr[i].t;
            if ((X - sx * fr[i].t).norm() < r_max && sx > -fr[i].L_back && sx < fr[i].L_fwd)
              (b == meshes::load_patch ? load_hit : kerf_hit)[i] = 1;
          }
      }

  // ---- the integrals, cell by cell
  const QGaussSimplex<3> quad(dm.degree + 1);
  const unsigned int     nq = quad.size();
  FEValues<3>            fu(
      dm.mapping, dm.fe, quad, update_gradients | update_quadrature_points | update_JxW_values);
  FEValues<3>                      fs(dm.mapping, dm.fe_scalar, quad, update_gradients);
  FEValues<3>                      fsp(dm.mapping,
                  dm.fe_scalar,
                  Quadrature<3>(dm.fe_scalar.get_unit_support_points()),
                  update_quadrature_points);
  const unsigned int               ns = dm.fe_scalar.n_dofs_per_cell();
  const FEValuesExtractors::Vector disp(0);
  std::vector<Tensor<2, 3>>        grad(nq);
  std::vector<double>              Jbar(np * nr, 0.0), Ibar(np * nr, 0.0);
  std::vector<double>              q(ns * nr);
  std::vector<Tensor<1, 3>>        D(ns);        // each support point's advance per unit q
  std::vector<bool>                on_edge(ns);  // on the saw-cut edge (FrontOptions::edge_tangent)
  std::vector<Tensor<1, 3>>        edge_e(ns);
  std::vector<bool>                node_free(ns);
  std::vector<Tensor<2, 3>>        sigma(nq), G(nq);
  std::vector<double>              W(nq);

  for (const auto& cell : dm.dof.active_cell_iterators())
  {
    if (!cell->is_locally_owned())
      continue;
    const Point<3> cc = cell->center();
    double         cr = 0;
    for (unsigned int v = 0; v < cell->n_vertices(); ++v)
      cr = std::max(cr, cc.distance(cell->vertex(v)));
    bool any = false;
    for (std::size_t i = 0; i < np && !any; ++i)
      any = cc.distance(fr[i].P) < fr[i].reach + cr;
    if (!any)
      continue;
    const typename Triangulation<3>::cell_iterator tc(cell);
    fsp.reinit(tc);
    std::fill(node_free.begin(), node_free.end(), false);
    for (const auto f : cell->face_indices())
      if (cell->face(f)->at_boundary())
      {
        const auto b = cell->face(f)->boundary_id();
        if (is_free(b))
          for (unsigned int a = 0; a < ns; ++a)
            if (dm.fe_scalar.has_support_on_face(a, f))
              node_free[a] = true;
      }
    bool fields_ready = false;
    bool any_edge     = false;
    for (unsigned int a = 0; a < ns; ++a)
    {
      on_edge[a] = false;
      if (o.edge_tangent)
      {
        const Point<3>& X = fsp.quadrature_point(a);
        Vec3            e{};
        on_edge[a] = o.edge_tangent({X[0], X[1], X[2]}, &e);
        edge_e[a]  = Tensor<1, 3>({e[0], e[1], e[2]});
        any_edge |= on_edge[a];
      }
    }
    for (std::size_t i = 0; i < np; ++i)
    {
      const FrontFrame& F = fr[i];
      if (cc.distance(F.P) >= F.reach + cr)
        continue;
      // q at the support points (DomainIntegralQFunction, "Geometry" type)
      bool nonzero = false;
      for (unsigned int a = 0; a < ns; ++a)
      {
        const Tensor<1, 3> X  = fsp.quadrature_point(a) - F.P;
        const double       s  = X * F.t;
        const double       r  = (X - s * F.t).norm();
        const double       ts = 1e-8 * (F.L_back + F.L_fwd);
        double             qt = 1.0;
        if (s > ts)
          qt = F.L_fwd > 0 ? 1.0 - s / F.L_fwd : 0.0;
        else if (s < -ts)
          qt = F.L_back > 0 ? 1.0 + s / F.L_back : 0.0;
        qt = std::clamp(qt, 0.0, 1.0);
        if (node_free[a] && !res.points[i].on_free_surface)
          qt = 0.0;
        for (std::size_t k = 0; k < nr; ++k)
        {
          const Ring&  R = o.rings[k];
          const double qr =
              r <= R.r_in ? 1.0 : (r >= R.r_out ? 0.0 : (R.r_out - r) / (R.r_out - R.r_in));
          q[k * ns + a] = qr * qt;
          nonzero |= q[k * ns + a] > 0;
        }
      }
      if (!nonzero)
        continue;
      for (unsigned int a = 0; a < ns; ++a)
      {
        D[a] = F.d;
        if (on_edge[a])
        {
          const double en = edge_e[a] * F.d; // d is the front's in-plane normal here
          if (std::abs(en) > 1e-3)
            D[a] = edge_e[a] / en;
        }
      }
      if (!fields_ready)
      {
        fu.reinit(cell);
        fs.reinit(tc);
        fu[disp].get_function_gradients(dm.ghosted, grad);
        for (unsigned int p = 0; p < nq; ++p)
        {
          G[p]                          = grad[p];
          const SymmetricTensor<2, 3> e = symmetrize(grad[p]);
          const SymmetricTensor<2, 3> sg =
              lambda * trace(e) * unit_symmetric_tensor<3>() + 2 * mu * e;
          sigma[p] = Tensor<2, 3>(sg);
          W[p]     = 0.5 * (sg * e);
        }
        fields_ready = true;
      }
      Tensor<2, 3> Rot; // rows d, n, t: local = Rot * global
      for (unsigned int j = 0; j < 3; ++j)
      {
        Rot[0][j] = F.d[j];
        Rot[1][j] = F.n[j];
        Rot[2][j] = F.t[j];
      }
      for (unsigned int p = 0; p < nq; ++p)
      {
        const Tensor<1, 3> X   = fu.quadrature_point(p) - F.P;
        const Tensor<1, 3> xl  = Rot * X;
        const auto         aux = williams_mode_I(xl[0], xl[1], mu, m.nu);
        const Tensor<2, 3> sL  = Rot * sigma[p] * transpose(Rot);
        const Tensor<2, 3> GL  = Rot * G[p] * transpose(Rot);
        const Tensor<1, 3> v   = G[p] * F.d; // du/dx1 in global components
        const Tensor<1, 3> sv  = sigma[p] * v;
        double             se  = 0; // sigma_aux : eps
        for (unsigned int a = 0; a < 3; ++a)
          for (unsigned int b = 0; b < 3; ++b)
            se += aux.sigma[a][b] * 0.5 * (GL[a][b] + GL[b][a]);
        Tensor<1, 3> Ivec; // the interaction integrand's vector before the dot with grad q (local)
        for (unsigned int j = 0; j < 3; ++j)
        {
          double t = 0;
          for (unsigned int a = 0; a < 3; ++a)
            t += sL[a][j] * aux.du[a][0] + aux.sigma[a][j] * GL[a][0];
          Ivec[j] = t - (j == 0 ? se : 0.0);
        }
        const Tensor<1, 3> Iglob = transpose(Rot) * Ivec;
        // with the edge rule the extension's direction varies: the interaction integrand for
        // every direction l of it, M_lj = sigma_aj u^aux_a,l + sigma^aux_aj u_a,l - (sigma^aux:eps)
        // delta_lj (local frame), contracted with the local gradient of q D
        Tensor<2, 3> M;
        if (any_edge)
          for (unsigned int l = 0; l < 3; ++l)
            for (unsigned int j = 0; j < 3; ++j)
            {
              double t = 0;
              for (unsigned int a = 0; a < 3; ++a)
                t += sL[a][j] * aux.du[a][l] + aux.sigma[a][j] * GL[a][l];
              M[l][j] = t - (l == j ? se : 0.0);
            }
        const double       w     = fu.JxW(p);
        for (std::size_t k = 0; k < nr; ++k)
        {
          Tensor<1, 3> gq;
          Tensor<2, 3> gD; // grad of the virtual extension q D: gD[l][j] = d(q D_l)/dx_j
          for (unsigned int a = 0; a < ns; ++a)
            if (q[k * ns + a] != 0)
            {
              const Tensor<1, 3> g = q[k * ns + a] * fs.shape_grad(a, p);
              gq += g;
              if (any_edge)
                gD += outer_product(D[a], g);
            }
          if (any_edge)
          {
            // J = int (sigma_kj u_k,l - W delta_lj) (q D_l),j dV / int q ds
            double t = -W[p] * trace(gD);
            for (unsigned int kk = 0; kk < 3; ++kk)
              for (unsigned int j = 0; j < 3; ++j)
                for (unsigned int l = 0; l < 3; ++l)
                  t += sigma[p][kk][j] * G[p][kk][l] * gD[l][j];
            Jbar[i * nr + k] += t * w;
            const Tensor<2, 3> gDL = Rot * gD * transpose(Rot);
            Ibar[i * nr + k] += scalar_product(M, gDL) * w;
          }
          else
          {
            Jbar[i * nr + k] += (sv * gq - W[p] * (F.d * gq)) * w;
            Ibar[i * nr + k] += (Iglob * gq) * w;
          }
        }
      }
    }
  }
  Jbar     = allreduce(Jbar, MPI_SUM, dm.comm);
  Ibar     = allreduce(Ibar, MPI_SUM, dm.comm);
  load_hit = allreduce(load_hit, MPI_MAX, dm.comm);
  kerf_hit = allreduce(kerf_hit, MPI_MAX, dm.comm);

  res.integrated_J.assign(nr, 0.0);
  const std::size_t k0 = nr >= 3 ? 1 : 0;
  for (std::size_t i = 0; i < np; ++i)
  {
    auto& P = res.points[i];
    P.J.resize(nr);
    P.K_I.resize(nr);
    double jmin = 1e300, jmax = -1e300;
    for (std::size_t k = 0; k < nr; ++k)
    {
      P.J[k]   = factor * Jbar[i * nr + k] / P.weight;
      P.K_I[k] = 0.5 * Ep * factor * Ibar[i * nr + k] / P.weight;
      res.integrated_J[k] += factor * Jbar[i * nr + k];
      if (k >= k0)
      {
        P.J_avg += P.J[k] / double(nr - k0);
        P.K_I_avg += P.K_I[k] / double(nr - k0);
        jmin = std::min(jmin, P.J[k]);
        jmax = std::max(jmax, P.J[k]);
      }
    }
    P.K_J                = (P.J_avg >= 0 ? 1 : -1) * std::sqrt(std::abs(P.J_avg) * Ep);
    P.ring_spread        = nr - k0 > 1 ? (jmax - jmin) / std::max(std::abs(P.J_avg), 1e-300) : 0.0;
    P.rings_disagree     = P.ring_spread > o.ring_tolerance;
    P.reaches_load_patch = load_hit[i] > 0;
    P.reaches_kerf       = kerf_hit[i] > 0;
    // end points are less reliable by nature; their flags are reported but not aggregated
    if (!P.end_point)
      res.any_rings_disagree |= P.rings_disagree;
    res.any_reaches_load_patch |= P.reaches_load_patch;
    res.any_reaches_kerf |= P.reaches_kerf;
  }
  res.t_integrals =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  return res;
}
} // namespace ccnbd::fem
