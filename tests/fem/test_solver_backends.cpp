// The two linear-solver backends of ElasticModel (ML through deal.II, PETSc CG + GAMG) give the
// same answers: K along the front of the penny and Tada edge-crack validation cases and the C-8
// Y* agree to 1e-6 relative. Both solve to ||r|| <= 1e-10 ||b|| here, so the tolerance holds with
// room: two solutions within 1e-10 in the residual differ by about kappa 1e-10 in the
// displacement, and J is a quadratic functional of it. PETSc's options database is read from the
// parameters and from PETSC_OPTIONS; a bad option is an error that names it.
#include "ccnbd/core/error.hpp"
#include "ccnbd/fem/domain_integral.hpp"
#include "ccnbd/fem/elasticity.hpp"
#include "ccnbd/fem/ystar.hpp"
#include "ccnbd/meshes/validation_meshes.hpp"

#include "fem_test_support.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>

using namespace ccnbd;

namespace
{
std::string workdir(const std::string& name)
{
  const auto d = test::workdir("solver-backends", name);
  std::filesystem::create_directories(d);
  return d;
}

fem::SolverOptions options(fem::SolverOptions::Backend b, const std::string& petsc = "")
{
  fem::SolverOptions so;
  so.backend       = b;
  so.rel_tol       = 1e-10;
  so.petsc_options = petsc;
  return so;
}

constexpr auto ml   = fem::SolverOptions::Backend::ml;
constexpr auto gamg = fem::SolverOptions::Backend::gamg;

struct PennyRun
{
  fem::SolveStats     stats;
  double              U = 0;
  std::vector<double> K;
};

// The penny crack of fem/src/validation.cpp at level 0, solved by one backend.
PennyRun run_penny(const meshes::MeshInfo& info, const fem::SolverOptions& so)
{
  const fem::Material m{10e9, 0.25};
  fem::ElasticModel   model(info.msh_path, 2, 0);
  fem::Load           load;
  load.pressure = -1e6;
  PennyRun r;
  r.stats = model.solve(m, load, so);
  r.U     = model.strain_energy();
  fem::FrontOptions fo;
  fo.points = info.fronts[0];
  fo.rings  = fem::default_rings(0.08 * 0.01);
  for (const auto& p : fem::domain_integrals(model, m, fo).points)
    r.K.push_back(p.K_J);
  return r;
}

meshes::MeshInfo penny_mesh(const std::string& dir)
{
  meshes::PennyCrackSpec s;
  s.h_front = s.a / 16;
  s.h_global = s.Rc / 8;
  return meshes::make_penny_crack_mesh(
      s, dir + "/penny.msh", fem::front_point_count(0.5 * M_PI * s.a, s.h_front));
}
} // namespace

TEST(SolverBackends, PennyCrackKAlongTheFrontAgreesToOneInAMillion)
{
  const auto     info = penny_mesh(workdir("penny"));
  const PennyRun a    = run_penny(info, options(ml));
  const PennyRun b    = run_penny(info, options(gamg));
  std::cout << "ML " << a.stats.iterations << " it, GAMG " << b.stats.iterations << " it; "
            << a.stats.n_dofs << " DoFs\n";
  EXPECT_EQ(a.stats.solver, "ml");
  EXPECT_EQ(b.stats.solver, "gamg");
  EXPECT_TRUE(a.stats.converged);
  EXPECT_TRUE(b.stats.converged);
  EXPECT_LE(b.stats.residual, 1e-10);
  EXPECT_TRUE(b.stats.amg_nodal); // block size 3
  EXPECT_NEAR(b.U / a.U, 1.0, 1e-6);
  ASSERT_EQ(a.K.size(), b.K.size());
  ASSERT_FALSE(a.K.empty());
  for (std::size_t i = 0; i < a.K.size(); ++i)
    EXPECT_NEAR(b.K[i] / a.K[i], 1.0, 1e-6) << "front point " << i;
}

TEST(SolverBackends, EdgeCrackAgainstTadaAgreesToOneInAMillion)
{
  meshes::EdgeCrackSpec s;
  s.h_front        = s.a / 8;
  s.h_global       = s.W / 4;
  const auto  dir  = workdir("edge");
  const auto  info = meshes::make_edge_crack_mesh(s, dir + "/edge.msh", 9);
  const fem::Material m{10e9, 0.25};
  std::vector<double> K[2];
  double              U[2] = {0, 0};
  int                 k    = 0;
  for (const auto b : {ml, gamg})
  {
    fem::ElasticModel model(info.msh_path, 2, 0);
    model.add_point_constraint({{s.W, 0.0, 0.0}, 0});
    fem::Load load;
    load.pressure = -1e6;
    const auto st = model.solve(m, load, options(b));
    EXPECT_TRUE(st.converged);
    U[k] = model.strain_energy();
    fem::FrontOptions fo;
    fo.points = fem::resample_polyline(info.fronts[0], fem::front_point_count(s.t, s.h_front));
    fo.rings  = fem::default_rings(0.08 * s.a);
    for (const auto& p : fem::domain_integrals(model, m, fo).points)
      K[k].push_back(p.K_J);
    ++k;
  }
  EXPECT_NEAR(U[1] / U[0], 1.0, 1e-6);
  ASSERT_EQ(K[0].size(), K[1].size());
  for (std::size_t i = 0; i < K[0].size(); ++i)
    EXPECT_NEAR(K[1][i] / K[0][i], 1.0, 1e-6) << "front point " << i;
}

TEST(SolverBackends, C8YstarAgreesToOneInAMillion)
{
  fem::AlphaPoint p[2];
  int             k = 0;
  for (const std::string solver : {"ml", "gamg"})
  {
    auto fp = fem::ystar_parameters();
    fp.set("ystar.n_alpha", "1");
    fp.set("ystar.alpha_min", "0.55");
    fp.set("fem.rel_tol", "1e-10");
    fp.set("fem.solver", solver);
    const auto r = fem::compute_ystar(
        test::dazhou_specimen("C-8"), fp, test::coarse_mesh(), workdir("c8-" + solver));
    ASSERT_EQ(r.curve.size(), 1u);
    p[k++] = r.curve[0];
  }
  std::cout << "Y*_G ML " << p[0].Y_energy << " GAMG " << p[1].Y_energy << "; iterations "
            << p[0].iterations << " / " << p[1].iterations << "\n";
  EXPECT_TRUE(p[0].converged && p[1].converged);
  EXPECT_NEAR(p[1].Y_energy / p[0].Y_energy, 1.0, 1e-6);
  EXPECT_NEAR(p[1].Y_mid / p[0].Y_mid, 1.0, 1e-6);
  EXPECT_NEAR(p[1].Y_meanK / p[0].Y_meanK, 1.0, 1e-6);
  ASSERT_GT(p[0].Y_compliance, 0); // ystar.compliance = morph: two more solves per backend
  EXPECT_NEAR(p[1].Y_compliance / p[0].Y_compliance, 1.0, 1e-6);
}

TEST(SolverBackends, PetscOptionsFromTheParametersOverrideTheDefaults)
{
  const auto     info = penny_mesh(workdir("options"));
  const PennyRun r    = run_penny(info, options(gamg, "-ksp_max_it 3"));
  EXPECT_EQ(r.stats.iterations, 3);
  EXPECT_FALSE(r.stats.converged);
}

TEST(SolverBackends, PetscOptionsEnvironmentIsRead)
{
  // PETSc reads PETSC_OPTIONS once, when this process first initialises it (this test runs in
  // a process of its own under ctest).
  setenv("PETSC_OPTIONS", "-ksp_max_it 2", 1);
  const auto     info = penny_mesh(workdir("env"));
  const PennyRun r    = run_penny(info, options(gamg));
  EXPECT_EQ(r.stats.iterations, 2);
  EXPECT_FALSE(r.stats.converged);
}

TEST(SolverBackends, AnUnknownPreconditionerIsAnErrorNamingIt)
{
  const auto info = penny_mesh(workdir("bad"));
  try
  {
    run_penny(info, options(gamg, "-pc_type no_such_pc"));
    FAIL() << "accepted -pc_type no_such_pc";
  }
  catch (const std::runtime_error& e)
  {
    const std::string what = e.what();
    EXPECT_NE(what.find("fem: PETSc"), std::string::npos) << what;
    EXPECT_NE(what.find("KSPSetFromOptions"), std::string::npos) << what;
  }
}

TEST(SolverBackends, TheSolverParameterNamesItsChoices)
{
  auto fp = fem::ystar_parameters();
  EXPECT_EQ(fp.text("fem.solver"), "ml");
  try
  {
    fp.set("fem.solver", "hypre");
    FAIL() << "accepted fem.solver = hypre";
  }
  catch (const InputError& e)
  {
    const std::string what = e.what();
    EXPECT_NE(what.find("fem.solver"), std::string::npos) << what;
    EXPECT_NE(what.find("gamg"), std::string::npos) << what;
  }
  fp.set("petsc.options", "-pc_gamg_threshold 0.05");
  EXPECT_EQ(fem::ystar_solver_options(fp).petsc_options, "-pc_gamg_threshold 0.05");
  fp.set("fem.solver", "gamg");
  EXPECT_EQ(fem::ystar_solver_options(fp).backend, fem::SolverOptions::Backend::gamg);
}
