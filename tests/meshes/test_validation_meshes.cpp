// Validation specimens (penny crack, edge crack, cracked Brazilian disc): every mesh carries the
// physical tags of the mesh contract, its sidecar has the front, and bad sizes are rejected.
#include "ccnbd/core/error.hpp"
#include "ccnbd/meshes/mesh_info.hpp"
#include "ccnbd/meshes/validation_meshes.hpp"

#include <deal.II/grid/grid_in.h>
#include <deal.II/grid/tria.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <unistd.h>

using namespace ccnbd::meshes;

namespace
{
std::string tmp(const std::string& name)
{
  const auto d =
      std::filesystem::temp_directory_path() / ("ccnbd-test-valmesh-" + std::to_string(::getpid()));
  std::filesystem::create_directories(d);
  return (d / name).string();
}

std::set<int> boundary_ids(const std::string& msh)
{
  dealii::Triangulation<3> tria;
  dealii::GridIn<3>        gi;
  gi.attach_triangulation(tria);
  std::ifstream in(msh);
  gi.read_msh(in);
  std::set<int> ids;
  for (const auto id : tria.get_boundary_ids())
    ids.insert(int(id));
  return ids;
}
} // namespace

TEST(ValidationMeshes, PennyCrackHasAllTagsAndAQuarterCircleFront)
{
  PennyCrackSpec s;
  s.h_front       = s.a / 6;
  s.h_global      = s.Rc / 3;
  const auto info = make_penny_crack_mesh(s, tmp("penny.msh"), 9);
  EXPECT_GT(info.n_tets, 100u);
  EXPECT_EQ(
      boundary_ids(info.msh_path),
      (std::set<int>{outer_surface, load_patch, crack_face, ligament, symmetry_z, symmetry_x}));
  ASSERT_EQ(info.fronts.size(), 1u);
  ASSERT_EQ(info.fronts[0].size(), 9u);
  for (const auto& p : info.fronts[0])
  {
    EXPECT_NEAR(std::hypot(p[0], p[2]), s.a, 1e-12);
    EXPECT_EQ(p[1], 0.0);
  }
  const auto back = read_mesh_info(sidecar_path(info.msh_path));
  EXPECT_EQ(back.fronts[0].size(), 9u);
  EXPECT_EQ(back.model, Model::eighth);
}

TEST(ValidationMeshes, EdgeCrackAndBrazilianDiscCarryTheContractTags)
{
  EdgeCrackSpec e;
  e.h_global    = e.W / 3;
  const auto ei = make_edge_crack_mesh(e, tmp("edge.msh"), 5);
  EXPECT_EQ(boundary_ids(ei.msh_path),
            (std::set<int>{outer_surface, load_patch, crack_face, ligament, symmetry_z}));
  EXPECT_NEAR(ei.fronts[0].back()[2], e.t, 1e-15);

  BrazilianCrackSpec b;
  b.h_global    = b.R / 3;
  const auto bi = make_brazilian_crack_mesh(b, tmp("brazilian.msh"), 5);
  EXPECT_EQ(
      boundary_ids(bi.msh_path),
      (std::set<int>{outer_surface, load_patch, crack_face, ligament, symmetry_z, symmetry_x}));
  EXPECT_NEAR(bi.load_half_width, b.patch_half_width, 1e-15);
}

TEST(ValidationMeshes, TadaFactorAndBadInput)
{
  EXPECT_NEAR(tada_edge_crack_factor(0.0), 1.12, 1e-15);
  EXPECT_NEAR(tada_edge_crack_factor(0.3), 1.12 - 0.0693 + 0.9495 - 0.58644 + 0.246159, 1e-9);
  PennyCrackSpec s;
  s.a = 0.2; // > Rc
  try
  {
    make_penny_crack_mesh(s, tmp("bad.msh"));
    FAIL() << "no error";
  }
  catch (const ccnbd::InputError& err)
  {
    EXPECT_NE(std::string(err.what()).find("crack radius a = 0.2 m must lie in (0, Rc = 0.1 m)"),
              std::string::npos)
        << err.what();
  }
  EXPECT_FALSE(std::filesystem::exists(tmp("bad.msh")));
}

TEST(ValidationMeshes, ScbHasSupportLoadAndCrackFacesWhereTheyBelong)
{
  ScbSpec s;
  s.h_front       = s.a / 4;
  s.h_global      = s.R / 3;
  const auto info = make_scb_mesh(s, tmp("scb.msh"), 5);
  EXPECT_GT(info.n_tets, 100u);
  dealii::Triangulation<3> tria;
  dealii::GridIn<3>        gi;
  gi.attach_triangulation(tria);
  std::ifstream in(info.msh_path);
  gi.read_msh(in);
  std::set<int> ids;
  double        crack_area = 0, support_area = 0;
  for (const auto& cell : tria.active_cell_iterators())
    for (const auto f : cell->face_indices())
    {
      if (!cell->face(f)->at_boundary())
        continue;
      const auto id = int(cell->face(f)->boundary_id());
      const auto c  = cell->face(f)->center();
      ids.insert(id);
      if (id == crack_face)
      {
        EXPECT_NEAR(c[1], 0.0, 1e-9);
        EXPECT_LT(c[0], s.a);
        crack_area += cell->face(f)->measure();
      }
      if (id == ligament)
        EXPECT_GT(c[0], s.a);
      if (id == support_patch)
      {
        EXPECT_NEAR(c[0], 0.0, 1e-9);
        EXPECT_LT(std::abs(c[1] - s.S), s.support_half_width);
        support_area += cell->face(f)->measure();
      }
      if (id == load_patch)
      {
        EXPECT_NEAR(std::hypot(c[0], c[1]), s.R, 0.01 * s.R);
        EXPECT_LT(c[1], s.patch_half_width);
      }
    }
  EXPECT_EQ(ids, (std::set<int>{outer_surface, load_patch, support_patch, crack_face, ligament,
                                symmetry_z}));
  EXPECT_NEAR(crack_area, s.a * 0.5 * s.B, 1e-9 * s.a * s.B);
  EXPECT_NEAR(support_area, 2 * s.support_half_width * 0.5 * s.B, 1e-9 * s.B * s.B);
  ASSERT_EQ(info.fronts.size(), 1u);
  EXPECT_NEAR(info.fronts[0].front()[0], s.a, 1e-15);
  ScbSpec bad = s;
  bad.S       = 0.06;
  EXPECT_THROW(make_scb_mesh(bad, tmp("bad-scb.msh")), ccnbd::InputError);
  EXPECT_FALSE(std::filesystem::exists(tmp("bad-scb.msh")));
}
