// Eq. 1 reproduces Table 1 of the paper; Eq. 3 reproduces the G-method's K_IC from G.
#include "ccnbd/compare/kic.hpp"
#include "ccnbd/core/error.hpp"
#include "ccnbd/core/reference.hpp"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

using namespace ccnbd;

namespace
{
const std::string data = CCNBD_SOURCE_DIR "/data/";
}

TEST(Kic, ReproducesTable1IsrmAndWangColumns)
{
  // Table 1 prints K_IC to 2 decimals: our values must round to them, i.e. lie within
  // 0.005 MPa*m^0.5 of the printed value.
  const auto set   = read_specimens(data + "dazhou-ccnbd.csv");
  const auto table = compare::kic_table(set);
  ASSERT_EQ(table.entries.size(), 8u);
  int compared = 0;
  for (const auto& e : table.entries)
  {
    ASSERT_TRUE(e.has_published) << e.specimen << " " << e.method;
    EXPECT_NEAR(e.kic, e.kic_published, 0.005e6) << e.specimen << " " << e.method;
    ++compared;
  }
  EXPECT_EQ(compared, 8);
}

TEST(Kic, MeansAndStandardDeviationsMatchSect22)
{
  const auto ref   = read_reference_values(data + "reference-kic.csv");
  const auto table = compare::kic_table(read_specimens(data + "dazhou-ccnbd.csv"));
  ASSERT_EQ(table.summary.size(), 2u);
  for (const auto& m : table.summary)
  {
    EXPECT_EQ(m.n, 4);
    // The paper gives means to 2 decimals: half a unit of the last digit.
    EXPECT_NEAR(m.mean, ref.at("kic_" + m.method + "_mean").value, 0.005e6) << m.method;
    // Its SDs (0.013, 0.017) are those of the K_IC values after rounding to 2 decimals (the
    // unrounded Wang values give 0.015): round ours the same way, then compare to 3 decimals.
    std::vector<double> rounded;
    for (const auto& e : table.entries)
      if (e.method == m.method)
        rounded.push_back(std::round(e.kic / 1e4) * 1e4);
    double mean = 0, ss = 0;
    for (double k : rounded)
      mean += k / rounded.size();
    for (double k : rounded)
      ss += (k - mean) * (k - mean);
    const double sd = std::sqrt(ss / (rounded.size() - 1));
    EXPECT_NEAR(sd, ref.at("kic_" + m.method + "_sd").value, 0.0005e6) << m.method;
    EXPECT_GT(m.sd, 0.5 * sd) << m.method;
    EXPECT_LT(m.sd, 1.5 * sd) << m.method;
  }
}

TEST(Kic, EnergyReleaseRateToToughness)
{
  // Sect. 4.3: G of about 93 J/m^2 with E = 3.66 GPa, nu = 0.28 gives 0.61 MPa*m^0.5 (plane strain).
  const auto   ref = read_reference_values(data + "reference-kic.csv");
  const double G   = ref.at("g_method_G_c8").value;
  const double E   = ref.at("dem_E_ucs").value;
  const double nu  = ref.at("dem_nu_ucs").value;
  const double k   = compare::kic_from_energy_release_rate(G, E, nu, compare::Condition::plane_strain);
  EXPECT_NEAR(k, ref.at("kic_g_method_c8").value, 0.005e6);
  const double ks = compare::kic_from_energy_release_rate(G, E, nu, compare::Condition::plane_stress);
  EXPECT_NEAR(ks * ks, G * E, 1e-6 * G * E);
  EXPECT_NEAR(k / ks, 1.0 / std::sqrt(1 - nu * nu), 1e-12);
  EXPECT_THROW(compare::kic_from_energy_release_rate(-1, E, nu, compare::Condition::plane_strain),
               InputError);
}

TEST(Kic, JsonSummaryHasUnitsInKeys)
{
  const auto set = read_specimens(data + "dazhou-ccnbd.csv");
  const auto j   = compare::to_json(compare::kic_table(set), set);
  ASSERT_EQ(j["results"].size(), 8u);
  EXPECT_EQ(j["results"][0]["specimen"], "C-1");
  EXPECT_TRUE(j["results"][0].contains("kic_Pa_sqrt_m"));
  EXPECT_EQ(j["summary"][1]["method"], "wang2013");
}
