// The parameters of `ccnbd ystar` (ystar.hpp): FEM, solver, rings, sweep; and the mesh parameters
// with the defaults of the Y* sweep (docs/fem-ystar.md, "Mesh study").
#include "ccnbd/fem/ystar.hpp"
#include "ccnbd/meshes/ccnbd_mesh.hpp"

namespace ccnbd::fem
{
ParameterSet ystar_parameters()
{
  ParameterSet p("Y*(alpha) by FEM under the straight-through crack assumption (fem/)");
  p.declare_real("material.E",
                 3.66e9,
                 Range::positive(),
                 "Pa",
                 "Young's modulus of the rock (Dazhou sandstone, paper Sect. 4.1); Y* does not "
                 "depend on it except through the Hertz contact width");
  p.declare_real("material.nu",
                 0.28,
                 Range::open(-1, 0.5),
                 "1",
                 "Poisson's ratio (paper Sect. 4.1); K = sqrt(E' J), E' = E/(1 - nu^2)");
  p.declare_real("platen.E",
                 0,
                 Range{0, 1e308, true, true},
                 "Pa",
                 "platen modulus for the Hertz contact; 0 = rigid platen");
  p.declare_real("platen.nu", 0.3, Range::open(-1, 0.5), "1", "platen Poisson's ratio");
  p.declare_real(
      "load.P",
      0,
      Range{0, 1e308, true, true},
      "N",
      "diametral load; 0 = the specimen's P_max (sets the Hertz width; Y* is per unit P)");
  p.declare_real("load.patch_scale",
                 1.0,
                 Range{0, 10, false, true},
                 "1",
                 "multiplies the Hertz contact half-width (sensitivity studies: 0.5, 2)");
  p.declare_integer("ystar.n_alpha",
                    14,
                    Range::closed(1, 200),
                    "number of crack lengths (>= 12 for a calibration, >= 3 for a fitted minimum)");
  p.declare_real("ystar.alpha_min",
                 0,
                 Range{0, 1, true, false},
                 "1",
                 "first alpha of the sweep; 0 = alpha0 + margin (alpha1 - alpha0)");
  p.declare_real("ystar.alpha_max",
                 0,
                 Range{0, 1, true, false},
                 "1",
                 "last alpha of the sweep; 0 = alpha1 - margin (alpha1 - alpha0)");
  p.declare_real("ystar.margin",
                 0.06,
                 Range{0, 0.3, true, false},
                 "1",
                 "fraction of (alpha1 - alpha0) left out at each end of the alpha range");
  p.declare_integer("fem.degree", 2, Range::closed(1, 2), "element degree (P2 default)");
  p.declare_integer(
      "fem.refinements", 0, Range::closed(0, 2), "global refinements of each gmsh mesh");
  p.declare_real(
      "fem.rel_tol",
      1e-8,
      Range{1e-14, 1e-4, true, true},
      "1",
      "CG stop: ||r|| <= rel_tol ||b|| (1e-8 and 1e-10 give the same Y* to 8 digits; 1e-6 moves it by "
      "7e-7; docs/fem-ystar.md)");
  p.declare_integer("fem.max_iterations",
                    500,
                    Range::closed(1, 100000),
                    "CG iteration limit; a run that hits it is flagged solver_not_converged "
                    "(well-posed CCNBD solves take 29-47 iterations with ML; a degenerate front "
                    "model ran 4000 without converging, 5.5 min)");
  p.declare_text("fem.solver",
                 "ml",
                 {"ml", "gamg"},
                 "linear solver: ml = CG + Trilinos ML through deal.II; gamg = PETSc KSPCG + "
                 "PCGAMG, block size 3, tuned by [petsc] options and PETSC_OPTIONS (the same Y* "
                 "to 1e-6; docs/fem-ystar.md \"Solver backends\" times both)");
  p.declare_text("petsc.options",
                 "",
                 {},
                 "PETSc options database entries for fem.solver = gamg, e.g. \"-pc_gamg_threshold "
                 "0.02 -ksp_monitor -log_view\"; read after PETSC_OPTIONS, so they win");
  p.declare_integer("fem.amg_sweeps",
                    2,
                    Range::closed(1, 10),
                    "Chebyshev smoother sweeps per ML level");
  p.declare_real("fem.amg_threshold",
                 0.02,
                 Range{0, 1, true, false},
                 "1",
                 "ML aggregation drop threshold");
  p.declare_integer("fem.amg_nodal",
                    1,
                    Range::closed(0, 1),
                    "1: ML aggregates the 3 DoFs of a node together (PDE equations = 3); 0: by DoF");
  p.declare_real("fem.amg_damping",
                 0,
                 Range{0, 2, true, true},
                 "1",
                 "ML prolongator smoothing factor: 0 = plain aggregation (setup 4x cheaper, 1.6x "
                 "more CG iterations, net faster; docs/fem-ystar.md), 4/3 = ML's smoothed "
                 "aggregation");
  p.declare_integer(
      "fem.amg_coarse_size", 2000, Range::closed(6, 100000), "ML direct coarse solve below this size");
  p.declare_text("ystar.mpi_mode",
                 "auto",
                 {"auto", "alphas", "solve", "serial"},
                 "under mpirun: alphas = each rank solves whole crack lengths (the curve equals the "
                 "1-rank one exactly), solve = every solve is distributed over the ranks, auto = "
                 "alphas when n_alpha >= ranks, serial = this rank alone computes the whole curve "
                 "(the members of an ensemble such as ccnbd ystar-table)");
  p.declare_text("ystar.compliance",
                 "morph",
                 {"morph", "polyfit", "off"},
                 "the compliance definition Y*_C (G = (P^2/2) dC/dA at fixed load): morph = on the "
                 "mesh of each crack length, morphed by +-delta along the crack (the whole front, "
                 "its ends sliding along the saw-cut edge; one or two extra solves per alpha, "
                 "ystar.compliance_difference), equal to "
                 "int J ds / L up to discretisation; polyfit = the earlier polynomial of U(A) "
                 "across the meshes of different crack lengths (mesh noise: -20 % to +28 % off the "
                 "energy value, issue 27); off = none");
  p.declare_real("ystar.compliance_delta",
                 0.02,
                 Range{0, 0.5, false, true},
                 "1",
                 "the virtual crack extension of the compliance morph, in units of h_front");
  p.declare_text("ystar.compliance_difference",
                 "forward",
                 {"central", "forward"},
                 "the compliance morph's difference: forward = (U(+delta) - U(0)) / dA, one extra "
                 "solve per alpha; central = (U(+delta) - U(-delta)) / 2 dA, two (on C-8 the two "
                 "differ by 0.006-0.06 %, the sweep takes 32 s against 46 s; docs/fem-ystar.md)");
  p.declare_integer("ystar.morph_check",
                    0,
                    Range::closed(0, 1),
                    "1: at every alpha also G = -dPi/dA of a same-topology virtual crack extension "
                    "(vertices near the front moved by +-delta q, outermost ring; two extra solves "
                    "per alpha), written as Y_morph: the global check of int J ds");
  p.declare_real("ystar.morph_delta",
                 0.02,
                 Range{0, 0.5, false, true},
                 "1",
                 "virtual crack extension of the morph check, in units of h_front");
  p.declare_integer("ystar.morph_ends",
                    0,
                    Range::closed(0, 1),
                    "morph check: 1 = q_t = 1 up to the front ends (the corner with the chevron "
                    "edge is distorted: +5 % on the coarse C-8 mesh, docs/fem-ystar.md), 0 = q_t "
                    "falls to 0 over the last segment at ends that are not on a symmetry plane");
  p.declare_integer("rings.n", 4, Range::closed(1, 8), "number of q-function rings");
  p.declare_real("rings.size_over_h",
                 1.0,
                 Range{0.2, 10, true, true},
                 "1",
                 "ring k: r_out = (k + 1) c, r_in = r_out/3 with c = size_over_h * h_front");
  p.declare_integer("rings.edge_slide",
                    1,
                    Range::closed(0, 1),
                    "1: where a q-domain meets the saw-cut edge, its virtual extension slides along "
                    "the edge (unit advance normal to the front), so that the cracked area grows "
                    "only behind the front; 0: the edge moves with the front's normal, the rule "
                    "before issue 26, which biases the front-end J (docs/fem-curved.md, \"Two "
                    "routes\")");
  p.declare_real("rings.tolerance",
                 0.02,
                 Range{0, 1, false, true},
                 "1",
                 "relative spread of J over the rings (ring 1 excluded) that is flagged");
  return p;
}

ParameterSet ystar_mesh_parameters()
{
  const ParameterSet base = meshes::ccnbd_mesh_parameters();
  ParameterSet       p(base.title());
  for (const auto& e : base.entries())
  {
    double      v   = e.number;
    std::string doc = e.doc;
    if (e.name == "mesh.h_front" || e.name == "mesh.h_global")
    {
      v = e.name == "mesh.h_front" ? 0.5e-3 : 8e-3;
      doc += " (Y* default: level 0 of the C-8 mesh study, within 0.3 % of the finest level; "
             "docs/fem-ystar.md)";
    }
    switch (e.kind)
    {
    case ParameterSet::Kind::real:
      p.declare_real(e.name, v, e.range, e.unit, doc);
      break;
    case ParameterSet::Kind::integer:
      p.declare_integer(e.name, long(v), e.range, doc);
      break;
    case ParameterSet::Kind::text:
      p.declare_text(e.name, e.text, e.choices, doc);
      break;
    }
  }
  return p;
}
SolverOptions ystar_solver_options(const ParameterSet& fp)
{
  SolverOptions so;
  so.backend         = fp.text("fem.solver") == "gamg" ? SolverOptions::Backend::gamg
                                                        : SolverOptions::Backend::ml;
  so.petsc_options   = fp.text("petsc.options");
  so.rel_tol         = fp.real("fem.rel_tol");
  so.max_iterations  = int(fp.integer("fem.max_iterations"));
  so.amg_sweeps      = int(fp.integer("fem.amg_sweeps"));
  so.amg_threshold   = fp.real("fem.amg_threshold");
  so.amg_nodal       = fp.integer("fem.amg_nodal") == 1;
  so.amg_damping     = fp.real("fem.amg_damping");
  so.amg_coarse_size = int(fp.integer("fem.amg_coarse_size"));
  return so;
}

} // namespace ccnbd::fem
