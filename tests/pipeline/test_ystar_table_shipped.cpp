// The shipped Y*_min table (data/ccnbd-ystar-table.csv) against a direct ccnbd ystar on two
// geometries off its grid, at the table's own settings (pipeline::table_member_defaults): the
// held-out check of docs/fem-ystar-table.md in small. Fails when the table no longer matches the
// FEM that made it. Tolerance 0.6 %: the largest of the 24 held-out errors was 0.53 %.
#include "ccnbd/compare/validity.hpp"
#include "ccnbd/compare/ystar_table.hpp"
#include "ccnbd/fem/ystar.hpp"
#include "ccnbd/pipeline/ystar_table_run.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>

using namespace ccnbd;

TEST(YstarTableShipped, MatchesADirectRunOffTheGrid)
{
  const auto range = compare::read_validity_range(CCNBD_SOURCE_DIR "/data/isrm-ccnbd-validity.csv");
  const auto table = compare::read_ystar_table(CCNBD_SOURCE_DIR "/data/ccnbd-ystar-table.csv", range);
  EXPECT_EQ(table.rows.size(), 444u);
  auto fp = fem::ystar_parameters();
  pipeline::table_member_defaults(fp);
  const auto mp = fem::ystar_mesh_parameters();
  // held-out geometries 1 and 5 of seed 1 (thick, near alpha1 = 0.73; thin, alpha1 = 0.49)
  for (const auto& q : {std::array<double, 3>{0.154255, 0.727827, 1.03792},
                        std::array<double, 3>{0.0965651, 0.489898, 0.587054}})
  {
    const auto s   = pipeline::table_specimen("held-out", q[0], q[1], q[2], table.grid);
    const auto dir = std::filesystem::temp_directory_path() / "ccnbd-ystar-table-shipped";
    const auto r   = fem::compute_ystar(s, fp, mp, dir.string());
    const auto L   = compare::ystar_table_value(table, q[0], q[1], q[2]);
    ASSERT_TRUE(L.inside) << L.reason;
    std::cout << "alpha0 " << q[0] << ", alpha1 " << q[1] << ", alphaB " << q[2] << ": direct "
              << r.minima[0].ymin << ", table " << L.ymin << " ("
              << 100 * (L.ymin / r.minima[0].ymin - 1) << " %)\n";
    EXPECT_NEAR(L.ymin / r.minima[0].ymin, 1.0, 0.006);
    std::filesystem::remove_all(dir);
  }
}
