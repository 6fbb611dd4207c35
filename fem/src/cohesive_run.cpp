// The load-step loop of the cohesive model (CohesiveModel::run; cohesive.hpp, docs/cohesive.md
// Sect. 2): first step at the elastic limit, Newton-Raphson with the consistent tangent under
// displacement or opening control (bordered Newton), step halving, energy books per step.
#include "ccnbd/fem/cohesive_impl.hpp"

namespace ccnbd::fem
{
using namespace dealii;

namespace
{
// Adaptive step (docs/cohesive.md Sect. 2): the error of the linear extrapolation of the load
// over the last step, e = |P_k - P_{k-1} - s_{k-1} (x_k - x_{k-1})| / P (x: the control
// variable; s_{k-1} the secant slope of the step before), grows as the square of the step, so
// the next step is scaled by sqrt(step_tol / e), within [0.5, 2]. Near the peak this bounds the
// sampling error of P_max by about step_tol / 4.
double curvature_factor(const std::vector<CohesiveStep>& st, const CohesiveControl& ctl)
{
  if (st.size() < 3)
    return 2.0;
  const bool  by_opening = ctl.mode == CohesiveControl::Mode::opening;
  const auto  x = [&](std::size_t i) { return by_opening ? st[i].control_opening : st[i].displacement; };
  const std::size_t k = st.size() - 1;
  const double dx0 = x(k - 1) - x(k - 2), dx1 = x(k) - x(k - 1);
  if (dx0 == 0)
    return 1.0;
  const double pred  = st[k - 1].P + (st[k - 1].P - st[k - 2].P) / dx0 * dx1;
  const double scale = std::max({std::abs(st[k].P), std::abs(st[k - 1].P), 1e-300});
  const double e     = std::abs(st[k].P - pred) / scale;
  return e > 0 ? std::clamp(std::sqrt(ctl.step_tol / e), 0.5, 2.0) : 2.0;
}
} // namespace

CohesiveResult CohesiveModel::run(double E, double nu, const CohesiveLaw& law,
                                  const CohesiveControl& ctl,
                                  const std::function<void(const CohesiveStep&)>& on_step)
{
  Impl& d = *impl_;
  if (!(E > 0) || !(nu > -1 && nu < 0.5))
    throw InputError("cohesive: E = " + format_g(E, 4) + " Pa, nu = " + format_g(nu, 4) +
                     " (valid: E > 0, -1 < nu < 0.5)");
  if (!(law.sigma_t > 0) || !(law.G_c > 0))
    throw InputError("cohesive: sigma_t = " + format_g(law.sigma_t, 4) + " Pa, G_c = " + format_g(law.G_c, 4) +
                     " J/m^2 (valid: both > 0)");
  if (law.kind == CohesiveLawKind::bilinear && !(law.delta0_ratio > 0 && law.delta0_ratio < 0.5))
    throw InputError("cohesive: delta0_ratio = " + format_g(law.delta0_ratio, 4) + " (valid: (0, 0.5))");
  if (!(ctl.step_tol >= 0 && ctl.step_tol <= 0.1) || !(ctl.max_step_over_dc > 0) ||
      !(ctl.cg_forcing >= 0 && ctl.cg_forcing <= 0.1))
    throw InputError("cohesive: control.step_tol = " + format_g(ctl.step_tol, 4) +
                     " (valid: [0, 0.1]), control.max_step_over_dc = " +
                     format_g(ctl.max_step_over_dc, 4) + " (valid: > 0), control.cg_forcing = " +
                     format_g(ctl.cg_forcing, 4) + " (valid: [0, 0.1])");
  const auto t_start = std::chrono::steady_clock::now();
  d.law              = law;
  d.ready            = true;
  d.kappa.assign(d.n_q, 0.0);
  d.u = 0;
  d.assemble_bulk(E, nu);

  CohesiveResult res;
  res.n_dofs           = d.dof.n_dofs();
  res.n_cells          = d.tria.n_active_cells();
  res.n_ligament_faces = d.faces.size();
  res.l_cz             = E / (1 - nu * nu) * law.G_c / (law.sigma_t * law.sigma_t);
  for (const auto& lf : d.faces)
    res.h_ligament_max = std::max(res.h_ligament_max, lf.diameter);
  res.min_elements_per_zone = std::numeric_limits<double>::max();
  const double dc           = law.delta_c();
  const double s            = d.setup.load_sign;

  // e_s: the load pattern; g = K_full e_s on the free rows (response to a unit Delta)
  Vector<double> es(d.dof.n_dofs()), g(d.dof.n_dofs());
  for (const auto i : d.load_dofs)
    es[i] = s;
  d.K_full.vmult(g, es);
  d.constraints.set_zero(g);

  Vector<double> fc, r, Ku, du, du2, rhs;
  int            total_cg = 0;
  double         force_scale = 0; // largest reaction so far (floor of the Newton tolerance)
  const auto     residual = [&](const Vector<double>& v, TrilinosWrappers::SparseMatrix* K,
                            bool secant, double& reaction, double& ref)
  {
    d.cohesive_terms(v, fc, K, secant);
    Ku.reinit(v.size());
    d.K_full.vmult(Ku, v);
    r = Ku;
    r += fc;
    reaction = 0;
    for (const auto i : d.load_dofs)
      reaction += s * r[i];
    ref = std::max({std::abs(reaction), fc.l2_norm(), 1e-3 * force_scale});
    d.constraints.set_zero(r);
  };
  // CG with the stored AMG; rebuilt when it gets slow; false if it does not converge
  const auto linear_solve = [&](const TrilinosWrappers::SparseMatrix& A, Vector<double>& x,
                                const Vector<double>& b, double rel_tol) -> bool
  {
    x.reinit(b.size());
    if (b.l2_norm() == 0)
      return true;
    for (int attempt = 0; attempt < 2; ++attempt)
    {
      if (!d.amg)
        d.build_amg(A);
      SolverControl         sc(4000, rel_tol * b.l2_norm(), false, false);
      SolverCG<Vector<double>> cg(sc);
      try
      {
        x = 0;
        cg.solve(A, x, b, *d.amg);
        total_cg += sc.last_step();
        if (sc.last_step() > ctl.rebuild_cg_iterations)
          d.amg.reset();
        return true;
      }
      catch (const std::exception&)
      {
        total_cg += sc.last_step();
        d.amg.reset(); // retry once with a fresh hierarchy of this matrix
      }
    }
    return false;
  };

  // One Newton solve to a target (Delta in displacement mode, the control opening otherwise).
  double     Delta = 0;
  const auto newton = [&](bool by_opening, double target, int& iters) -> bool
  {
    if (!by_opening)
    {
      for (const auto i : d.load_dofs)
        d.u[i] += s * (target - Delta);
      Delta = target;
    }
    double reaction = 0, ref = 0;
    for (iters = 0; iters <= ctl.max_newton; ++iters)
    {
      bool secant = false;
      residual(d.u, &d.K_t, secant, reaction, ref);
      const double c_err = by_opening ? target - d.opening_at(d.u, d.control_dof) : 0.0;
      if (!std::isfinite(r.l2_norm()))
        return false;
      if (r.l2_norm() <= ctl.newton_tol * std::max(ref, 1e-300) &&
          std::abs(c_err) <= 1e-9 * dc)
        return true;
      if (iters == ctl.max_newton)
        return false;
      // inexact Newton (Eisenstat & Walker 1996, forcing term eta_k <= ||r_k||/ref): the
      // linear solve needs no more accuracy than the nonlinear residual it corrects
      const double eta = ctl.cg_forcing > 0
                             ? std::max(ctl.cg_tol, std::min(ctl.cg_forcing,
                                                             r.l2_norm() / std::max(ref, 1e-300)))
                             : ctl.cg_tol;
      rhs = r;
      rhs *= -1.0;
      if (!linear_solve(d.K_t, du, rhs, eta))
      {
        residual(d.u, &d.K_t, true, reaction, ref); // fall back to the secant tangent
        if (!linear_solve(d.K_t, du, rhs, eta))
          return false;
      }
      d.constraints.set_zero(du);
      if (by_opening)
      {
        rhs = g;
        rhs *= -1.0;
        if (!linear_solve(d.K_t, du2, rhs, eta))
          return false;
        d.constraints.set_zero(du2);
        const double cII = 2 * du2[d.control_dof];
        if (std::abs(cII) < 1e-300)
          return false;
        const double dD = (c_err - 2 * du[d.control_dof]) / cII;
        du.add(dD, du2);
        for (const auto i : d.load_dofs)
          du[i] += s * dD;
        Delta += dD;
      }
      d.u += du;
    }
    return false;
  };

  // ---- step 1: the response to a unit Delta with the initial stiffness K0 (a linear problem),
  // scaled so that the largest ligament opening is delta_0 (bilinear: still linear, exact) or
  // 0.1 delta_0 (exponential: nonlinear from the start), then equilibrated by Newton.
  {
    Vector<double> zero(d.dof.n_dofs()), x;
    d.cohesive_terms(zero, fc, &d.K_t, false);
    rhs = g;
    rhs *= -1.0;
    if (!linear_solve(d.K_t, x, rhs, ctl.cg_tol))
      throw std::runtime_error("cohesive: the linear elastic solve failed");
    d.constraints.set_zero(x);
    x += es;
    d.u            = x;
    double max_open = 0;
    for (const auto& p : ligament_state())
      max_open = std::max(max_open, p.opening);
    if (!(max_open > 0))
      throw std::runtime_error("cohesive: the load does not open the ligament");
    const double frac  = law.kind == CohesiveLawKind::bilinear ? 1.0 : 0.1;
    const double onset = frac * law.delta_0() / max_open;
    d.u *= onset;
    Delta = onset;
  }
  int it0 = 0;
  if (!newton(false, Delta, it0))
    throw std::runtime_error("cohesive: no equilibrium at the first load step");
  const double onset = Delta;

  // ---- the load history
  Vector<double> u_prev, du_last; // du_last, dDelta_last: the last converged increment
  double         dDelta_last = 0, inc_last = 0;
  double         W = 0, P_prev = 0, Delta_prev = 0, c_prev = 0;
  double         inc      = 0; // control increment (opening mode) or Delta increment
  const double   d_target = ctl.step_over_dc * dc;
  int            step = 0, cuts_total = 0;
  const auto     commit = [&](int iters, int cuts, int cg_its)
  {
    double reaction = 0, ref = 0;
    residual(d.u, nullptr, false, reaction, ref);
    // history update and the energies of this state
    double U_coh = 0, D = 0, A_cr = 0, A_pz = 0, h_pz = 0;
    for (const auto& lf : d.faces)
    {
      const std::size_t n = lf.dofs.size();
      bool              in_zone = false;
      for (std::size_t q = 0; q < lf.JxW.size(); ++q)
      {
        double uy = 0;
        for (std::size_t i = 0; i < n; ++i)
          uy += lf.N[q * n + i] * d.u[lf.dofs[i]];
        double& k = d.kappa[lf.q0 + q];
        k         = std::max(k, 2 * uy);
        U_coh += 0.5 * law.recoverable(2 * uy, k) * lf.JxW[q];
        D += 0.5 * law.dissipation(k) * lf.JxW[q];
        if (k >= dc)
          A_cr += lf.JxW[q];
        else if (law.damage(k) > 0)
        {
          A_pz += lf.JxW[q];
          in_zone = true;
        }
      }
      if (in_zone)
        h_pz = std::max(h_pz, lf.diameter);
    }
    const double U = 0.5 * (d.u * Ku);
    W += 0.5 * (reaction + P_prev) * (Delta - Delta_prev);
    CohesiveStep st;
    st.step              = step;
    st.displacement      = d.setup.displacement_factor * Delta;
    st.P                 = d.setup.force_factor * reaction;
    st.control_opening   = d.opening_at(d.u, d.control_dof);
    for (const auto& lf : d.faces)
      for (const auto i : lf.dofs)
        st.max_opening = std::max(st.max_opening, 2 * d.u[i]);
    const double ef      = d.setup.energy_factor;
    st.W_ext             = ef * W;
    st.U_elastic         = ef * U;
    st.U_cohesive        = ef * U_coh;
    st.D_dissipated      = ef * D;
    st.balance_error     = W > 0 ? std::abs(W - U - U_coh - D) / W : 0.0;
    st.cracked_area      = d.setup.area_factor * A_cr;
    st.process_zone_area = d.setup.area_factor * A_pz;
    st.newton_iterations = iters;
    st.cg_iterations     = cg_its;
    st.cuts              = cuts;
    st.h_zone_max        = h_pz;
    // zone length in node spacings h/p of the face (p = element degree): a P2 face carries a
    // quadratic opening, and P2 at 2.3 faces per zone gives P_max within 0.05 % of 1.5 mm faces
    // (docs/cohesive.md Sect. 8)
    if (h_pz > 0)
      res.min_elements_per_zone =
          std::min(res.min_elements_per_zone, res.l_cz * d.setup.degree / h_pz);
    res.steps.push_back(st);
    res.P_global_max = std::max(res.P_global_max, st.P);
    if (!res.peak_passed && st.P > res.P_max)
    {
      res.P_max                = st.P;
      res.displacement_at_peak = st.displacement;
      res.peak_step            = step;
    }
    P_prev      = reaction;
    Delta_prev  = Delta;
    force_scale = std::max(force_scale, std::abs(reaction));
    if (on_step)
      on_step(st);
    ++step;
  };
  commit(it0, 0, total_cg);
  c_prev = d.opening_at(d.u, d.control_dof);
  inc    = ctl.mode == CohesiveControl::Mode::opening ? d_target : 0.5 * onset;

  while (true)
  {
    const auto& last = res.steps.back();
    if (step > ctl.max_steps)
    {
      res.flags.push_back("max_steps reached (" + std::to_string(ctl.max_steps) + ")");
      res.completed = true;
      break;
    }
    // the first peak: confirmed once the load has fallen by peak_drop below the largest load so
    // far; P_max is then frozen (a later rise, e.g. the cracked halves carrying load by arch
    // action on the compressive zone near the platens, is reported, not taken as the peak)
    if (!res.peak_passed && res.peak_step >= 0 && last.P < res.P_max * (1 - ctl.peak_drop))
      res.peak_passed = true;
    if (res.peak_passed && last.P > res.P_max)
    {
      res.rise_after_peak = true;
      res.flags.push_back("the load rises again after the first peak: P = " + format_g(last.P, 4) +
                          " N > P_max at step " + std::to_string(last.step) +
                          " (the cracked halves carry load on the compressive zone)");
      res.completed = true;
      break;
    }
    if (res.peak_passed &&
        (last.P < ctl.stop_fraction * res.P_max ||
         (ctl.stop_after_peak > 0 && last.P < (1 - ctl.stop_after_peak) * res.P_max)))
    {
      res.completed = true;
      break;
    }
    if (last.control_opening > ctl.max_opening_over_dc * dc)
    {
      res.completed = true;
      break;
    }
    if (last.cracked_area >= 0.999999 * d.setup.area_factor * ligament_area())
    {
      res.flags.push_back("ligament fully cracked");
      res.completed = true;
      break;
    }
    u_prev                 = d.u;
    const double Delta_old = Delta;
    int          cuts = 0, iters = 0;
    const int    cg0 = total_cg;
    bool         ok  = false;
    while (cuts <= ctl.max_cuts)
    {
      // secant predictor: the last converged increment, scaled to this one (the damage history
      // is committed only after convergence, so the converged state does not depend on it)
      if (ctl.secant_predictor && inc_last > 0 && du_last.size() == d.u.size())
      {
        d.u.add(inc / inc_last, du_last);
        Delta = Delta_old + inc / inc_last * dDelta_last;
      }
      ok = ctl.mode == CohesiveControl::Mode::opening ? newton(true, c_prev + inc, iters)
                                                      : newton(false, Delta_old + inc, iters);
      if (ok)
        break;
      d.u   = u_prev;
      Delta = Delta_old;
      d.amg.reset();
      inc *= 0.5;
      ++cuts;
    }
    if (!ok)
    {
      std::ostringstream os;
      os << "Newton failed at step " << step << " after " << ctl.max_cuts
         << " step halvings (control "
         << (ctl.mode == CohesiveControl::Mode::opening ? "opening" : "displacement")
         << ", last increment " << format_g(inc * 2, 4) << " m, load-line displacement "
         << format_g(d.setup.displacement_factor * Delta_old, 4) << " m, P "
         << format_g(res.steps.back().P, 4) << " N)";
      if (ctl.mode == CohesiveControl::Mode::displacement && res.peak_step >= 0)
        os << "; snap-back suspected: use control.mode = opening";
      res.failure = os.str();
      break;
    }
    cuts_total += cuts;
    du_last = d.u;
    du_last -= u_prev;
    dDelta_last = Delta - Delta_old;
    inc_last    = inc;
    commit(iters, cuts, total_cg - cg0);
    // step size: fixed target d_target of tip opening per step (step_tol = 0) or adaptive
    const double c_now    = d.opening_at(d.u, d.control_dof);
    const bool   adaptive = ctl.step_tol > 0;
    const double f_curv   = adaptive ? curvature_factor(res.steps, ctl) : 2.0;
    if (ctl.mode == CohesiveControl::Mode::opening)
      inc = adaptive ? std::min(ctl.max_step_over_dc * dc, inc * std::min(f_curv, cuts ? 1.0 : 2.0))
                     : std::min(d_target, inc * (cuts ? 1.0 : 1.5));
    else
    {
      const double dc_meas = c_now - c_prev;
      const double tip_cap = adaptive ? ctl.max_step_over_dc * dc : d_target;
      const double factor  = std::min(dc_meas > 0 ? tip_cap / dc_meas : 2.0, f_curv);
      inc *= std::clamp(factor, 0.5, cuts ? 1.0 : 2.0);
      // a limit point: the halvings have shrunk the displacement step to nothing (the load can
      // only be followed by lowering the displacement: snap-back), reported, not crept along
      if (inc < 1e-4 * onset)
      {
        res.failure = "displacement step collapsed to " + format_g(inc, 4) + " m (< 1e-4 of the first "
                      "step) at step " + std::to_string(step) + ", P " + format_g(res.steps.back().P, 4) +
                      " N: a limit point that displacement control cannot pass; snap-back "
                      "suspected: use control.mode = opening";
        break;
      }
    }
    c_prev = c_now;
  }
  if (cuts_total > 0)
    res.flags.push_back(std::to_string(cuts_total) + " step halvings (Newton did not converge)");
  if (res.min_elements_per_zone < ctl.min_elements_per_zone)
    res.flags.push_back("cohesive zone under-resolved: l_cz/h = " +
                        format_g(res.min_elements_per_zone, 4) + " < " + format_g(ctl.min_elements_per_zone, 4) +
                        " node spacings h = face/p, p = " + std::to_string(d.setup.degree) +
                        " (l_cz = " + format_g(res.l_cz, 4) + " m)");
  if (res.min_elements_per_zone == std::numeric_limits<double>::max())
    res.min_elements_per_zone = 0;
  // an unstable jump (snap-through) crossed at fixed control: the released energy goes into
  // motion that a quasi-static model does not book, so the balance error jumps in one step
  for (std::size_t i = 1; i < res.steps.size(); ++i)
    if (res.steps[i].balance_error - res.steps[i - 1].balance_error > 5e-3)
    {
      std::ostringstream os;
      os << "unstable jump at step " << res.steps[i].step << ": P " << format_g(res.steps[i - 1].P, 4)
         << " -> " << format_g(res.steps[i].P, 4) << " N, cracked area " << format_g(res.steps[i - 1].cracked_area, 4)
         << " -> " << format_g(res.steps[i].cracked_area, 4) << " m^2, energy balance error "
         << format_g(100 * res.steps[i].balance_error, 4) << " % (energy not booked: motion)"
         << (ctl.mode == CohesiveControl::Mode::displacement ? "; use control.mode = opening" : "");
      res.flags.push_back(os.str());
      break;
    }
  if (!res.peak_passed)
    res.flags.push_back("peak not passed (no load drop of " + format_g(100 * ctl.peak_drop, 4) +
                        " % below the largest load; P_max is the largest sampled load)");
  res.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  return res;
}
} // namespace ccnbd::fem
