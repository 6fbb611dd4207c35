// A lab's specimens through the Y*_min table (ystar_table.hpp, add_table_ystar).
#include "ccnbd/compare/ystar_table.hpp"

#include <algorithm>
#include <cstdio>

namespace ccnbd::compare
{
std::vector<std::string> add_table_ystar(SpecimenSet& set, const YstarTable& t, bool with_uv)
{
  std::vector<std::string> flags;
  const UVFit              uv = fit_uv(t);
  for (auto& s : set.specimens)
  {
    const auto L = ystar_table_value(t, s.alpha0, s.alpha1, s.alphaB);
    if (!L.inside)
    {
      char b[200];
      std::snprintf(b, sizeof b,
                    "; nearest valid geometry alpha0 = %.4f, alpha1 = %.4f, alphaB = %.4f "
                    "(table Y*_min %.4f)",
                    L.nearest_alpha0, L.nearest_alpha1, L.nearest_alphaB, L.nearest_ymin);
      flags.push_back("specimen " + s.name + " is outside the Y* table's range (" + L.reason +
                      ")" + b + ": no table K_IC");
      continue;
    }
    s.ymin["table"]    = L.ymin;
    if (with_uv)
      s.ymin["table_uv"] = uv_value(uv, t, s.alpha0, s.alpha1, s.alphaB);
  }
  for (const char* m : {"table", "table_uv"})
    if ((with_uv || std::string(m) == "table") && std::find(set.ymin_methods.begin(), set.ymin_methods.end(), m) == set.ymin_methods.end())
      set.ymin_methods.push_back(m);
  return flags;
}
} // namespace ccnbd::compare
