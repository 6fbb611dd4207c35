#include "ccnbd/compare/kic.hpp"

#include "ccnbd/core/error.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace ccnbd::compare
{
double kic_from_ystar(double Pmax, double B, double D, double ystar)
{
  return Pmax / (B * std::sqrt(D)) * ystar;
}

double kic_from_energy_release_rate(double G, double E, double nu, Condition c)
{
  if (!(G >= 0) || !(E > 0) || !(nu > -1 && nu < 0.5))
    throw InputError("K from G: need G >= 0, E > 0 and -1 < nu < 0.5 (got G = " +
                     std::to_string(G) + " J/m^2, E = " + std::to_string(E) +
                     " Pa, nu = " + std::to_string(nu) + ")");
  return c == Condition::plane_stress ? std::sqrt(G * E) : std::sqrt(G * E / (1.0 - nu * nu));
}

KicTable kic_table(const SpecimenSet& set)
{
  KicTable t;
  for (const auto& s : set.specimens)
    for (const auto& m : set.ymin_methods)
    {
      if (!s.ymin.count(m)) // e.g. the Y* table outside its range: flagged by the caller
        continue;
      KicEntry e;
      e.specimen = s.name;
      e.method   = m;
      e.ystar    = s.ymin.at(m);
      e.kic      = kic_from_ystar(s.Pmax, s.B, s.D(), e.ystar);
      if (const auto it = s.kic_published.find(m); it != s.kic_published.end())
      {
        e.has_published = true;
        e.kic_published = it->second;
      }
      t.entries.push_back(e);
    }
  for (const auto& m : set.ymin_methods)
  {
    MethodSummary ms;
    ms.method = m;
    double sum = 0, sum2 = 0;
    for (const auto& e : t.entries)
      if (e.method == m)
      {
        ++ms.n;
        sum += e.kic;
      }
    ms.mean = ms.n ? sum / ms.n : 0.0;
    for (const auto& e : t.entries)
      if (e.method == m)
        sum2 += (e.kic - ms.mean) * (e.kic - ms.mean);
    ms.sd = ms.n > 1 ? std::sqrt(sum2 / (ms.n - 1)) : 0.0;
    t.summary.push_back(ms);
  }
  return t;
}

nlohmann::json to_json(const KicTable& t, const SpecimenSet& set)
{
  nlohmann::json j;
  j["specimen_file"] = set.path;
  j["formula"]       = "K_IC = P_max/(B*sqrt(D))*Y*_min (Eq. 1, ISRM 1995)";
  j["source"]        = set.comments;
  auto& rows         = j["results"];
  rows               = nlohmann::json::array();
  for (const auto& e : t.entries)
  {
    nlohmann::json r = {{"specimen", e.specimen},
                        {"method", e.method},
                        {"ystar_min", e.ystar},
                        {"kic_Pa_sqrt_m", e.kic}};
    if (e.has_published)
    {
      r["kic_published_Pa_sqrt_m"] = e.kic_published;
      r["kic_minus_published_Pa_sqrt_m"] = e.kic - e.kic_published;
    }
    rows.push_back(r);
  }
  auto& sum = j["summary"];
  sum       = nlohmann::json::array();
  for (const auto& m : t.summary)
    sum.push_back({{"method", m.method},
                   {"n", m.n},
                   {"kic_mean_Pa_sqrt_m", m.mean},
                   {"kic_sd_Pa_sqrt_m", m.sd}});
  return j;
}

std::string to_text(const KicTable& t)
{
  std::ostringstream os;
  char               buf[256];
  std::snprintf(buf,
                sizeof buf,
                "%-10s %-12s %8s %16s %16s\n",
                "specimen",
                "Y* method",
                "Y*_min",
                "K_IC [MPa m^.5]",
                "published");
  os << buf;
  for (const auto& e : t.entries)
  {
    char pub[32] = "-";
    if (e.has_published)
      std::snprintf(pub, sizeof pub, "%.3f", e.kic_published / 1e6);
    std::snprintf(buf,
                  sizeof buf,
                  "%-10s %-12s %8.3f %16.4f %16s\n",
                  e.specimen.c_str(),
                  e.method.c_str(),
                  e.ystar,
                  e.kic / 1e6,
                  pub);
    os << buf;
  }
  os << "\n";
  for (const auto& m : t.summary)
  {
    std::snprintf(buf,
                  sizeof buf,
                  "%-23s mean %.4f  sd %.4f MPa m^0.5 (n = %d)\n",
                  m.method.c_str(),
                  m.mean / 1e6,
                  m.sd / 1e6,
                  m.n);
    os << buf;
  }
  return os.str();
}
} // namespace ccnbd::compare
