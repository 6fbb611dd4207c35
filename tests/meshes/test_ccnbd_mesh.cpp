// gmsh meshes of the CCNBD disc: crack area and front length against the closed forms, physical
// tags on the right faces (read back with deal.II), reduced models against each other, the
// straight polyline against the STCA, the sidecar, and every error case (no file written).
// std::array<double, 2> points are written {x, z} (brace elision): intended.
#pragma GCC diagnostic ignored "-Wmissing-braces"
#include "ccnbd/core/error.hpp"
#include "ccnbd/meshes/ccnbd_mesh.hpp"
#include "ccnbd/meshes/mesh_info.hpp"

#include <deal.II/grid/grid_in.h>
#include <deal.II/grid/tria.h>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

using namespace ccnbd::meshes;
namespace fs = std::filesystem;

namespace
{
ChevronGeometry c8()
{
  const double R = 36.9e-3;
  return ChevronGeometry::from_notch(R, 30.50e-3, 0.241 * R, 0.727 * R);
}

std::string out_dir()
{
  const std::string d = ::testing::TempDir() + "ccnbd_meshes/";
  fs::create_directories(d);
  return d;
}

/// A coarse request (tests must be quick): h_front 1 mm, h_global 8 mm.
CcnbdMeshRequest coarse(Model m, double alpha, const std::string& name)
{
  auto r             = mesh_request(ccnbd_mesh_parameters(), c8());
  r.model            = m;
  r.crack            = CrackKind::straight;
  r.crack_length     = alpha * r.geometry.R;
  r.h_front          = 1.0e-3;
  r.h_global         = 8.0e-3;
  r.refine_radius    = 3e-3;
  r.grading_distance = 0.5 * r.geometry.R;
  r.msh_path         = out_dir() + name + ".msh";
  return r;
}

/// Boundary ids of the mesh by what the face centre says they must be; counts per id.
struct TagCheck
{
  std::map<int, int> count;
  int                wrong = 0;
  std::string        first_wrong;
};

/// Reads `path` with deal.II (stream reader, as fem/ does) and checks every boundary face.
/// `cracked(x, z)`: whether a point of the crack plane lies in the cracked region.
TagCheck check_tags(const std::string&                         path,
                    const CcnbdMeshRequest&                    r,
                    const std::function<bool(double, double)>& cracked)
{
  dealii::Triangulation<3> tria;
  dealii::GridIn<3>        in;
  in.attach_triangulation(tria);
  std::ifstream f(path);
  in.read_msh(f);
  const auto&  g   = r.geometry;
  const double eps = 1e-7, w = r.load_half_width, k = 0.5 * r.kerf_width;
  const bool   eighth = r.model == Model::eighth;
  const bool   sym_x  = eighth || r.model == Model::quarter;
  TagCheck     t;
  for (const auto& cell : tria.active_cell_iterators())
  {
    EXPECT_EQ(cell->material_id(), material_tag);
    for (const auto& face : cell->face_iterators())
    {
      if (!face->at_boundary())
        continue;
      const auto c  = face->center();
      const int  id = face->boundary_id();
      int        expected;
      const bool rim = std::hypot(c[0], c[1]) > g.R - 0.5e-3;
      if (r.model == Model::full && rim) // full: no ligament; rim faces may have y = 0
        expected = std::abs(c[1]) < w ? load_patch : outer_surface;
      else if (std::abs(c[1]) < eps)
        expected = cracked(c[0], c[2]) ? crack_face : ligament;
      else if (k > 0 && std::abs(std::abs(c[1]) - k) < eps)
        expected = kerf_wall;
      else if (sym_x && std::abs(c[0]) < eps)
        expected = symmetry_x;
      else if (eighth && std::abs(c[2]) < eps)
        expected = symmetry_z;
      else if (std::abs(std::abs(c[2]) - 0.5 * g.B) < eps)
        expected = outer_surface;
      else if (rim)
        expected = std::abs(c[1]) < w ? load_patch : outer_surface;
      else
        expected = kerf_wall; // the saw rim of a slot
      ++t.count[id];
      if (id != expected && t.wrong++ == 0)
        t.first_wrong = "face at (" + std::to_string(c[0]) + ", " + std::to_string(c[1]) + ", " +
                        std::to_string(c[2]) + ") has id " + std::to_string(id) + ", expected " +
                        std::to_string(expected);
    }
  }
  return t;
}

std::function<bool(double, double)> stca_region(const ChevronGeometry& g, double a)
{
  return [g, a](double x, double z) { return std::abs(x) < std::max(a, g.notch_half_length(z)); };
}
} // namespace

TEST(CcnbdMesh, EighthCrackAreaAndFrontLengthMatchClosedFormsForSeveralA)
{
  const auto g = c8();
  for (const double alpha : {0.3, 0.5, 0.68})
  {
    const auto   r     = coarse(Model::eighth, alpha, "eighth");
    const auto   info  = generate_ccnbd_mesh(r);
    const double a     = alpha * g.R;
    const double exact = 0.5 * (notch_area(g) + g.ligament_area(a));
    EXPECT_NEAR(info.crack_area, exact, 0.005 * exact) << "alpha " << alpha;
    EXPECT_NEAR(info.crack_area_exact, exact, 1e-12);
    EXPECT_NEAR(info.front_length, 0.5 * g.ligament_width(a), 1e-9) << "alpha " << alpha;
    EXPECT_GT(info.n_front_segments, 0.5 * g.ligament_width(a) / r.h_front * 0.8);
    EXPECT_GT(info.quality_min, 0.01);
    EXPECT_LE(info.quality_max, 1.0 + 1e-12);
    ASSERT_EQ(info.fronts.size(), 1u);
    EXPECT_NEAR(info.fronts[0].back()[2], g.ligament_half_width(a), 1e-12);
  }
}

TEST(CcnbdMesh, EighthTagsAreOnTheRightFacesInDealII)
{
  const auto r    = coarse(Model::eighth, 0.5, "eighth_tags");
  const auto info = generate_ccnbd_mesh(r);
  auto       t    = check_tags(r.msh_path, r, stca_region(r.geometry, r.crack_length));
  EXPECT_EQ(t.wrong, 0) << t.first_wrong;
  for (const int id : {outer_surface, load_patch, crack_face, ligament, symmetry_z, symmetry_x})
    EXPECT_GT(t.count[id], 0) << "no face with id " << id;
  EXPECT_EQ(t.count[crack_face], static_cast<int>(info.n_crack_triangles));
  EXPECT_EQ(t.count.count(kerf_wall), 0u);
}

TEST(CcnbdMesh, ReducedModelsHoldTheRightShareOfTheCrack)
{
  const auto   g     = c8();
  const double alpha = 0.5, a = alpha * g.R;
  for (const Model m : {Model::quarter, Model::half, Model::full})
  {
    const auto   r     = coarse(m, alpha, "model_" + to_string(m));
    const auto   info  = generate_ccnbd_mesh(r);
    const double exact = side_count(m) * (notch_area(g) + g.ligament_area(a));
    EXPECT_NEAR(info.crack_area, exact, 0.005 * exact) << to_string(m);
    EXPECT_NEAR(info.front_length, side_count(m) * g.ligament_width(a), 1e-9) << to_string(m);
    EXPECT_EQ(info.fronts.size(), m == Model::quarter ? 1u : 2u);
    auto t = check_tags(r.msh_path, r, stca_region(g, a));
    EXPECT_EQ(t.wrong, 0) << to_string(m) << ": " << t.first_wrong;
    EXPECT_GT(t.count[load_patch], 0);
    EXPECT_EQ(t.count.count(symmetry_z), 0u);
    EXPECT_EQ(t.count.count(symmetry_x), m == Model::quarter ? 1u : 0u);
    if (m == Model::full) // both lips of the opened crack carry the crack tag
      EXPECT_EQ(t.count[crack_face], 2 * static_cast<int>(info.n_crack_triangles));
    else
      EXPECT_EQ(t.count[crack_face], static_cast<int>(info.n_crack_triangles));
  }
}

TEST(CcnbdMesh, StraightPolylineReproducesTheStraightThroughCrack)
{
  const auto   g = c8();
  const double a = 0.45 * g.R, ze = g.ligament_half_width(a);
  auto         rs  = coarse(Model::quarter, 0.45, "poly_ref");
  const auto   ref = generate_ccnbd_mesh(rs);
  auto         rp  = coarse(Model::quarter, 0.45, "poly_straight");
  rp.crack         = CrackKind::polyline;
  rp.front         = {{a, 1.3 * ze}, {a, 0.4 * ze}, {a, -0.2 * ze}, {a, -1.2 * ze}};
  const auto poly  = generate_ccnbd_mesh(rp);
  EXPECT_NEAR(poly.crack_area_exact, ref.crack_area_exact, 1e-12);
  EXPECT_NEAR(poly.front_length_exact, ref.front_length_exact, 1e-12);
  EXPECT_NEAR(poly.crack_area, ref.crack_area_exact, 0.005 * ref.crack_area_exact);
  EXPECT_NEAR(poly.front_length, 2 * ze, 1e-9);
  const auto t = check_tags(rp.msh_path, rp, stca_region(g, a));
  EXPECT_EQ(t.wrong, 0) << t.first_wrong;
}

TEST(CcnbdMesh, CurvedPolylineMeshAreaMatchesItsOutline)
{
  const auto   g = c8();
  const double a = 0.45 * g.R, c = 20.0;
  auto         r = coarse(Model::quarter, 0.45, "poly_curved");
  r.crack        = CrackKind::polyline;
  r.front.clear();
  for (int i = -10; i <= 10; ++i)
  {
    const double z = 0.5 * g.B * i / 10.0;
    r.front.push_back({a + c * z * z, z});
  }
  const auto info = generate_ccnbd_mesh(r);
  EXPECT_NEAR(info.crack_area, info.crack_area_exact, 0.005 * info.crack_area_exact);
  EXPECT_NEAR(info.front_length, info.front_length_exact, 1e-9);
  EXPECT_GT(info.crack_area_exact, notch_area(g) + g.ligament_area(a)); // bowed forward
}

TEST(CcnbdMesh, FrontPastAlpha1EndsOnTheFacesInEighthAndQuarterModels)
{
  const auto   g = c8();
  const double h = 0.5 * g.B, a = 0.85 * g.R; // past a1 = 0.727 R
  for (const Model m : {Model::eighth, Model::quarter})
  {
    auto r  = coarse(m, 0.5, "through_" + to_string(m));
    r.crack = CrackKind::polyline;
    r.front = m == Model::eighth ? std::vector<Point2>{{a, 0}, {a, 0.5 * h}, {a, h}}
                                 : std::vector<Point2>{{a, -h}, {a, 0}, {a, h}};
    const auto   info  = generate_ccnbd_mesh(r);
    const double exact = side_count(m) * 2 * a * h;
    EXPECT_NEAR(info.crack_area_exact, exact, 1e-12) << to_string(m);
    EXPECT_NEAR(info.crack_area, exact, 0.005 * exact) << to_string(m);
    EXPECT_NEAR(info.front_length, side_count(m) * g.B, 1e-9) << to_string(m);
    ASSERT_EQ(info.fronts.size(), 1u);
    EXPECT_NEAR(std::abs(info.fronts[0].back()[2]), h, 1e-12);
    const auto t = check_tags(r.msh_path, r, stca_region(g, a));
    EXPECT_EQ(t.wrong, 0) << to_string(m) << ": " << t.first_wrong;
  }
  // mixed: from the lower saw-cut edge (a = 0.55 R) to the upper face at x = 0.8 R
  auto r  = coarse(Model::quarter, 0.5, "through_mixed");
  r.crack = CrackKind::polyline;
  r.front.clear();
  const double z0 = -1.2 * g.ligament_half_width(0.55 * g.R);
  for (int i = 0; i <= 6; ++i)
    r.front.push_back({(0.55 + 0.25 * i / 6.0) * g.R, z0 + (h - z0) * i / 6.0});
  const auto info = generate_ccnbd_mesh(r);
  EXPECT_NEAR(info.crack_area, info.crack_area_exact, 0.005 * info.crack_area_exact);
  EXPECT_NEAR(info.front_length, info.front_length_exact, 1e-9);
  EXPECT_NEAR(info.fronts[0].back()[2], h, 1e-12);
}

TEST(CcnbdMesh, KerfOfFiniteWidthHasSlotWalls)
{
  const auto g = c8();
  for (const Model m : {Model::eighth, Model::quarter})
  {
    auto r          = coarse(m, 0.5, "kerf_" + to_string(m));
    r.kerf_width    = 1.0e-3;
    const auto info = generate_ccnbd_mesh(r);
    // crack face: the ligament strip between the saw-cut edge and the front only
    const double exact = side_count(m) * g.ligament_area(r.crack_length);
    EXPECT_NEAR(info.crack_area_exact, exact, 1e-12);
    EXPECT_NEAR(info.crack_area, exact, 0.01 * exact) << to_string(m);
    const double a = r.crack_length;
    auto         t = check_tags(
        r.msh_path, r, [g, a](double x, double z) { return x < a && x > g.notch_half_length(z); });
    EXPECT_EQ(t.wrong, 0) << to_string(m) << ": " << t.first_wrong;
    EXPECT_GT(t.count[kerf_wall], 0);
  }
}

TEST(CcnbdMesh, NotchAloneHasTheSawCutEdgeAsFront)
{
  const auto g    = c8();
  auto       r    = coarse(Model::eighth, 0.5, "notch");
  r.crack         = CrackKind::notch;
  const auto info = generate_ccnbd_mesh(r);
  EXPECT_NEAR(info.crack_area, 0.5 * notch_area(g), 0.005 * 0.5 * notch_area(g));
  // the saw arc from (a0, 0) to (a1, B/2), meshed by chords
  EXPECT_NEAR(info.front_length, info.front_length_exact, 0.002 * info.front_length_exact);
}

TEST(CcnbdMesh, SidecarRoundTripsAndTheMeshIsReproducible)
{
  const auto r  = coarse(Model::eighth, 0.55, "sidecar");
  const auto i1 = generate_ccnbd_mesh(r);
  const auto j  = read_mesh_info(sidecar_path(r.msh_path));
  EXPECT_EQ(j.model, Model::eighth);
  EXPECT_EQ(j.n_tets, i1.n_tets);
  EXPECT_DOUBLE_EQ(j.crack_area, i1.crack_area);
  EXPECT_DOUBLE_EQ(j.load_half_width, r.load_half_width);
  ASSERT_EQ(j.fronts.size(), 1u);
  EXPECT_EQ(j.fronts[0].size(), i1.fronts[0].size());
  std::ifstream     f1(r.msh_path);
  const std::string first((std::istreambuf_iterator<char>(f1)), {});
  const auto        i2 = generate_ccnbd_mesh(r);
  std::ifstream     f2(r.msh_path);
  const std::string second((std::istreambuf_iterator<char>(f2)), {});
  EXPECT_EQ(i2.n_tets, i1.n_tets);
  EXPECT_TRUE(first == second) << "same request, different .msh";
}

TEST(CcnbdMesh, HxtMesherGivesTheSameTagsAndCrack)
{
  auto r             = coarse(Model::eighth, 0.5, "hxt");
  r.algorithm_3d     = "hxt";
  const auto   info  = generate_ccnbd_mesh(r);
  const auto   g     = r.geometry;
  const double exact = 0.5 * (notch_area(g) + g.ligament_area(r.crack_length));
  EXPECT_NEAR(info.crack_area, exact, 0.005 * exact);
  auto t = check_tags(r.msh_path, r, stca_region(g, r.crack_length));
  EXPECT_EQ(t.wrong, 0) << t.first_wrong;
}

TEST(CcnbdMesh, BadRequestsThrowAndWriteNothing)
{
  const auto expect_error = [](CcnbdMeshRequest r, const std::string& text)
  {
    r.msh_path = out_dir() + "bad.msh";
    fs::remove(r.msh_path);
    fs::remove(sidecar_path(r.msh_path));
    try
    {
      generate_ccnbd_mesh(r);
      ADD_FAILURE() << "no InputError for " << text;
    }
    catch (const ccnbd::InputError& e)
    {
      EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
    }
    EXPECT_FALSE(fs::exists(r.msh_path));
    EXPECT_FALSE(fs::exists(sidecar_path(r.msh_path)));
  };
  const auto g    = c8();
  const auto base = coarse(Model::eighth, 0.5, "bad");
  auto       r    = base;
  r.kerf_width    = 1.1 * g.a0;
  expect_error(r, "narrower than the notch");
  r = base, r.crack_length = 0.8 * g.R;
  expect_error(r, "valid range (a0, a1)");
  r = base, r.h_front = 0;
  expect_error(r, "h_front = 0 mm is out of range");
  r = base, r.h_global = 0.5 * r.h_front;
  expect_error(r, "h_global");
  r = base, r.load_half_width = 0.6 * g.R;
  expect_error(r, "load_half_width");
  r = base, r.crack = CrackKind::polyline;
  r.front = {{0.5 * g.R, 0}, {0.5 * g.a0, 2e-3}, {0.5 * g.R, 4e-3}, {0.5 * g.R, 10e-3}};
  expect_error(r, "leaves the ligament");
  r = base, r.algorithm_3d = "netgen";
  expect_error(r, "algorithm_3d = 'netgen'");
  r = base, r.msh_path = out_dir() + "bad.vtu";
  try
  {
    generate_ccnbd_mesh(r);
    ADD_FAILURE() << "no InputError for a path without .msh";
  }
  catch (const ccnbd::InputError& e)
  {
    EXPECT_NE(std::string(e.what()).find("must end in .msh"), std::string::npos);
  }
  r          = base;
  r.geometry = ChevronGeometry{};
  expect_error(r, "chevron geometry is not set");
}

namespace
{
/// Mean edge length of the cells that have a vertex within 1e-7 m of p.
double mean_edge_at(const std::string& path, const dealii::Point<3>& p, int* n_cells)
{
  dealii::Triangulation<3> tria;
  dealii::GridIn<3>        in;
  in.attach_triangulation(tria);
  std::ifstream f(path);
  in.read_msh(f);
  double sum = 0;
  int    n = 0;
  *n_cells = 0;
  for (const auto& cell : tria.active_cell_iterators())
  {
    bool touches = false;
    for (unsigned v = 0; v < cell->n_vertices(); ++v)
      touches = touches || cell->vertex(v).distance(p) < 1e-7;
    if (!touches)
      continue;
    ++*n_cells;
    for (unsigned l = 0; l < cell->n_lines(); ++l)
      sum += cell->line(l)->diameter(), ++n;
  }
  return n > 0 ? sum / n : 0.0;
}
} // namespace

// mesh.h_front_end (default off): size h_front_end within front_end_radius of the front's end
// on the saw-cut edge (the corner whose mesh moves J there by +-5 %, docs/fem-curved.md). On
// the coarse mesh (h_front 1 mm) the elements at the end point must shrink below h_front, the
// end at z = 0 (symmetry plane) must not be refined, and bad values are clear errors.
TEST(CcnbdMesh, FrontEndSizeFieldRefinesTheCornerOnly)
{
  const auto   g = c8();
  auto         r = coarse(Model::eighth, 0.5, "front_end_off");
  const double a = r.crack_length, zb = g.ligament_half_width(a);
  const auto   off = generate_ccnbd_mesh(r);
  int          n_off = 0, n_on = 0, n_mid_off = 0, n_mid_on = 0;
  const double h_off     = mean_edge_at(r.msh_path, {a, 0, zb}, &n_off);
  const double h_mid_off = mean_edge_at(r.msh_path, {a, 0, 0}, &n_mid_off);
  r.msh_path          = out_dir() + "front_end_on.msh";
  r.h_front_end       = 0.25 * r.h_front;
  r.front_end_radius  = 1e-3;
  const auto on       = generate_ccnbd_mesh(r);
  const double h_on     = mean_edge_at(r.msh_path, {a, 0, zb}, &n_on);
  const double h_mid_on = mean_edge_at(r.msh_path, {a, 0, 0}, &n_mid_on);
  std::cout << "front end: mean edge " << h_off * 1e3 << " -> " << h_on * 1e3 << " mm ("
            << n_off << " -> " << n_on << " cells), at z = 0 " << h_mid_off * 1e3 << " -> "
            << h_mid_on * 1e3 << " mm; tets " << off.n_tets << " -> " << on.n_tets << "\n";
  ASSERT_GT(n_off, 0);
  ASSERT_GT(n_on, 0);
  EXPECT_LT(h_on, 0.5 * r.h_front); // refined: the target is h_front / 4
  EXPECT_LT(h_on, 0.6 * h_off);
  EXPECT_GT(on.n_tets, off.n_tets);
  EXPECT_NEAR(on.crack_area, off.crack_area, 0.005 * off.crack_area); // same crack
  EXPECT_GT(h_mid_on, 0.7 * h_mid_off); // the end on the symmetry plane is left as it was

  const auto expect_error = [](CcnbdMeshRequest q, const std::string& text)
  {
    q.msh_path = out_dir() + "bad_end.msh";
    try
    {
      generate_ccnbd_mesh(q);
      ADD_FAILURE() << "no InputError for " << text;
    }
    catch (const ccnbd::InputError& e)
    {
      EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
    }
  };
  auto q = r;
  q.h_front_end = 2 * q.h_front;
  expect_error(q, "h_front_end = 2 mm is out of range (valid range 0 (off) or (0, h_front = 1 mm])");
  q.h_front_end = -1e-4;
  expect_error(q, "h_front_end");
  q = r, q.front_end_radius = 0;
  expect_error(q, "front_end_radius = 0 mm is out of range");
  auto p = ccnbd_mesh_parameters();
  EXPECT_EQ(p.real("mesh.h_front_end"), 0.0); // off by default: STCA meshes unchanged
  EXPECT_EQ(mesh_request(p, g).h_front_end, 0.0);
}
