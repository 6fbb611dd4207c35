// A calibrated DEM material as a data file (issue 26; docs/dem-calibration.md Sect. 1).
#include "ccnbd/dem/calibrated_material.hpp"

#include "ccnbd/core/error.hpp"
#include "ccnbd/dem/scene.hpp"

#include "ccnbd/core/format.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>

namespace ccnbd::dem
{
namespace
{

std::string pct(double v)
{
  char buf[32];
  std::snprintf(buf, sizeof buf, "%+.2f %%", 100 * v);
  return buf;
}

// "k = v; k = v" and back (the identity as one text value of the file).
std::string join_identity(const std::vector<std::pair<std::string, std::string>>& id)
{
  std::string s;
  for (const auto& [k, v] : id)
    s += (s.empty() ? "" : "; ") + k + " = " + v;
  return s;
}

std::vector<std::pair<std::string, std::string>> split_identity(const std::string& s)
{
  std::vector<std::pair<std::string, std::string>> id;
  std::stringstream                                ss(s);
  std::string                                      item;
  while (std::getline(ss, item, ';'))
  {
    const auto eq = item.find('=');
    if (eq != std::string::npos)
      id.emplace_back(trim(item.substr(0, eq)), trim(item.substr(eq + 1)));
  }
  return id;
}

// The declared content of a material file: the material keys, and what the calibration says.
ParameterSet file_parameters()
{
  ParameterSet p = material_parameters();
  p.declare_text("calibration.strength_scene", "", {}, "scene whose P_max was calibrated");
  p.declare_text("calibration.strength_scene_identity", "", {},
                 "its identity: every scene parameter but the specimen, seed, run and calibrated keys");
  p.declare_text("calibration.modulus_scene", "", {}, "UCS scene whose E (and nu) was calibrated");
  p.declare_text("calibration.modulus_scene_identity", "", {}, "its identity");
  p.declare_text("calibration.command", "", {}, "the command that wrote the file");
  p.declare_text("calibration.specimen", "", {}, "the strength scene's specimen (P_max target)");
  const Range any = Range::closed(-1e308, 1e308), nonneg = Range::closed(0, 1e308);
  for (const char* q : {"peak_force", "youngs_modulus", "poisson_ratio"})
  {
    const std::string k = q, unit = k == "peak_force" ? "N" : k == "youngs_modulus" ? "Pa" : "-";
    p.declare_real("calibration.target_" + k, 0, nonneg, unit, "target (0: not a target)");
    p.declare_real("calibration.reached_" + k, 0, any, unit, "value of the last iteration");
    p.declare_real("calibration.error_" + k, 0, any, "-", "relative residual (reached/target - 1)");
  }
  p.declare_real("calibration.tolerance", 0.02, Range::open(0, 1), "-", "relative tolerance");
  p.declare_integer("calibration.iterations", 1, Range::closed(1, 100), "iterations run");
  p.declare_integer("calibration.seed_strength", -1, Range::closed(-1, 1e15),
                    "packing seed of the strength scene (the first of seeds_strength)");
  p.declare_integer("calibration.seeds_strength", 1, Range::closed(1, 1000),
                    "seeds whose mean P_max was calibrated");
  p.declare_integer("calibration.seed_modulus", -1, Range::closed(-1, 1e15), "packing seed");
  return p;
}
} // namespace

const std::vector<std::string>& calibrated_keys()
{
  static const std::vector<std::string> k = {"bond.tensile_strength",
                                             "bond.tensile_strength_sd",
                                             "bond.shear_strength",
                                             "bond.shear_strength_sd",
                                             "bond.youngs_modulus",
                                             "particle.youngs_modulus",
                                             "bond.stiffness_ratio",
                                             "particle.stiffness_ratio"};
  return k;
}

namespace
{
// A parameter's value as a scene identity records it.
std::string identity_value(const ParameterSet::Entry& e)
{
  return e.kind == ParameterSet::Kind::text ? e.text : format_g(e.number, 9);
}
} // namespace

std::vector<std::pair<std::string, std::string>> scene_identity(const std::string& scene_path)
{
  ParameterSet p = scene_parameters();
  p.parse_file(scene_path);
  const auto&                                      ck = calibrated_keys();
  std::vector<std::pair<std::string, std::string>> id;
  for (const auto& e : p.entries())
  {
    if (e.name == "scene.specimen" || e.name == "scene.specimens" || e.name == "scene.seed" ||
        e.name.rfind("run.", 0) == 0 || std::find(ck.begin(), ck.end(), e.name) != ck.end())
      continue;
    id.emplace_back(e.name, identity_value(e));
  }
  std::sort(id.begin(), id.end());
  return id;
}

std::string CalibratedMaterial::scene_overrides() const
{
  std::string particle = "[particle]\n", bond = "[bond]\n";
  for (const auto& [k, v] : values)
    (k.rfind("bond.", 0) == 0 ? bond : particle) +=
        k.substr(k.find('.') + 1) + " = " + format_g(v, 9) + "   # calibrated: " + path + "\n";
  return "\n# The calibrated material " + path + "\n" + particle + bond;
}

std::string calibrated_material_text(const CalibrationOptions& o, const CalibrationResult& r)
{
  const auto&        L = r.iterations.back();
  const auto&        t = o.targets;
  std::ostringstream os;
  os << "# Calibrated DEM micro-parameters, written by `ccnbd dem calibrate` (issue 26,\n"
     << "# docs/dem-calibration.md). Valid only for scenes with the identity of the strength scene\n"
     << "# below (its particle sizes, packing, load model and time step): `ccnbd report` refuses it\n"
     << "# for any other scene.\n#\n# command: " << o.command_line << "\n#\n# targets:";
  if (t.peak_force > 0)
    os << " P_max " << format_g(t.peak_force, 9) << " N (" << o.strength_scene << ", mean of " << o.seeds
       << " seed" << (o.seeds > 1 ? "s" : "") << ")";
  if (t.youngs_modulus > 0)
    os << ", E " << format_g(t.youngs_modulus / 1e9, 9) << " GPa";
  if (t.poisson_ratio > 0)
    os << ", nu " << format_g(t.poisson_ratio, 9);
  os << " (" << o.modulus_scene << "); tolerance " << format_g(100 * o.tolerance, 9) << " %\n#\n"
     << "# iteration, strength factor, modulus factor, stiffness-ratio factor, P_max [N] (residual),"
     << " E [GPa] (residual), nu (residual)\n";
  for (const auto& it : r.iterations)
    os << "#   " << it.iteration << ", " << format_g(it.factors.strength, 9) << ", "
       << format_g(it.factors.modulus, 9) << ", " << format_g(it.factors.ratio, 9) << ", "
       << format_g(it.response.peak_force, 9) << " (" << pct(it.error_peak_force) << "), "
       << format_g(it.response.youngs_modulus / 1e9, 9) << " (" << pct(it.error_modulus) << "), "
       << format_g(it.response.poisson_ratio, 9) << " (" << pct(it.error_poisson) << ")\n";
  os << "\n[calibration]\n"
     << "strength_scene = \"" << o.strength_scene << "\"\n"
     << "strength_scene_identity = \""
     << (o.strength_scene.empty() ? "" : join_identity(scene_identity(o.strength_scene))) << "\"\n"
     << "modulus_scene = \"" << o.modulus_scene << "\"\n"
     << "modulus_scene_identity = \""
     << (o.modulus_scene.empty() ? "" : join_identity(scene_identity(o.modulus_scene))) << "\"\n"
     << "command = \"" << o.command_line << "\"\n"
     << "target_peak_force = " << format_g(t.peak_force, 9) << "\n"
     << "reached_peak_force = " << format_g(L.response.peak_force, 9) << "\n"
     << "error_peak_force = " << format_g(L.error_peak_force, 9) << "\n"
     << "target_youngs_modulus = " << format_g(t.youngs_modulus, 9) << "\n"
     << "reached_youngs_modulus = " << format_g(L.response.youngs_modulus, 9) << "\n"
     << "error_youngs_modulus = " << format_g(L.error_modulus, 9) << "\n"
     << "target_poisson_ratio = " << format_g(t.poisson_ratio, 9) << "\n"
     << "reached_poisson_ratio = " << format_g(L.response.poisson_ratio, 9) << "\n"
     << "error_poisson_ratio = " << format_g(L.error_poisson, 9) << "\n"
     << "tolerance = " << format_g(o.tolerance, 9) << "\n"
     << "iterations = " << r.iterations.size() << "\n"
     << "seeds_strength = " << o.seeds << "\n";
  for (const auto& [key, path] :
       {std::pair<const char*, std::string>{"seed_strength", o.strength_scene},
        {"seed_modulus", o.modulus_scene}})
    if (!path.empty())
    {
      ParameterSet p = scene_parameters();
      p.parse_file(path);
      os << key << " = " << p.integer("scene.seed") << "\n";
      if (path == o.strength_scene)
        os << "specimen = \"" << p.text("scene.specimen") << "\"\n";
    }
  // The calibrated values of the strength scene (the modulus scene shares the factors).
  ParameterSet cal = scene_parameters();
  cal.parse_text(calibrated_scene_text(o.strength_scene.empty() ? o.modulus_scene : o.strength_scene,
                                       r.factors, 0),
                 "calibrated scene");
  for (const char* sec : {"particle", "bond"})
  {
    os << "\n[" << sec << "]\n";
    for (const auto& k : calibrated_keys())
      if (k.rfind(std::string(sec) + ".", 0) == 0)
        os << k.substr(k.find('.') + 1) << " = " << format_g(cal.real(k), 9) << "\n";
  }
  return os.str();
}

CalibratedMaterial read_calibrated_material(const std::string& path)
{
  ParameterSet p = file_parameters();
  p.parse_file(path);
  CalibratedMaterial m;
  m.path = path;
  for (const auto& e : p.entries())
  {
    const bool calibrated =
        std::find(calibrated_keys().begin(), calibrated_keys().end(), e.name) !=
        calibrated_keys().end();
    if (calibrated && !e.set_by_file)
      throw InputError(path + ": key '" + e.name +
                       "' is missing (a calibrated material gives every scaled key: rerun "
                       "`ccnbd dem calibrate --material-out`)");
    if (!calibrated && e.name.rfind("calibration.", 0) != 0 && e.set_by_file)
      throw InputError(path + ": key '" + e.name +
                       "' is not a calibrated key (a material file holds only the scaled keys; "
                       "the particle sizes belong to the scene)");
    if (calibrated)
      m.values[e.name] = e.number;
  }
  m.strength_scene    = p.text("calibration.strength_scene");
  m.modulus_scene     = p.text("calibration.modulus_scene");
  m.strength_identity = split_identity(p.text("calibration.strength_scene_identity"));
  m.modulus_identity  = split_identity(p.text("calibration.modulus_scene_identity"));
  if (m.strength_scene.empty() || m.strength_identity.empty())
    throw InputError(path + ": key 'calibration.strength_scene_identity' is missing or empty: "
                            "not a material written by `ccnbd dem calibrate --material-out`");
  m.command               = p.text("calibration.command");
  m.specimen              = p.text("calibration.specimen");
  m.target_peak_force     = p.real("calibration.target_peak_force");
  m.target_youngs_modulus = p.real("calibration.target_youngs_modulus");
  m.target_poisson_ratio  = p.real("calibration.target_poisson_ratio");
  m.peak_force            = p.real("calibration.reached_peak_force");
  m.youngs_modulus        = p.real("calibration.reached_youngs_modulus");
  m.poisson_ratio         = p.real("calibration.reached_poisson_ratio");
  m.error_peak_force      = p.real("calibration.error_peak_force");
  m.error_youngs_modulus  = p.real("calibration.error_youngs_modulus");
  m.error_poisson_ratio   = p.real("calibration.error_poisson_ratio");
  m.tolerance             = p.real("calibration.tolerance");
  m.iterations            = static_cast<int>(p.integer("calibration.iterations"));
  m.seed_strength         = p.integer("calibration.seed_strength");
  m.seed_modulus          = p.integer("calibration.seed_modulus");
  m.seeds_strength        = static_cast<int>(p.integer("calibration.seeds_strength"));
  return m;
}

void check_material_fits_scene(const CalibratedMaterial& m, const std::string& scene_path)
{
  const auto                                 id = scene_identity(scene_path);
  std::map<std::string, std::string>         mine(m.strength_identity.begin(), m.strength_identity.end());
  std::map<std::string, std::string>         theirs(id.begin(), id.end());
  std::string                                diff;
  int                                        n = 0;
  // A key the material's file does not name was added to the scenes after the calibration: the
  // scene matches where it leaves that key at its default (the calibrated runs had it so).
  std::map<std::string, std::string> defaults;
  const ParameterSet                 declared = scene_parameters();
  for (const auto& e : declared.entries())
    defaults[e.name] = identity_value(e);
  for (const auto& [k, v] : theirs)
  {
    const auto        it = mine.find(k);
    const bool        absent = it == mine.end();
    const std::string w      = absent ? "(not in the file)" : it->second;
    if (absent && defaults.count(k) && defaults.at(k) == v)
      continue;
    if (w != v)
      diff += std::string(n++ ? "; " : "") + k + " = " + v + " in the scene, " + w +
              " in the material's";
  }
  for (const auto& [k, v] : mine)
    if (!theirs.count(k))
      diff += std::string(n++ ? "; " : "") + k + " = " + v + " in the material's, not a scene key";
  if (n)
    throw InputError(m.path + ": the material was calibrated on the scene " + m.strength_scene +
                     ", not on " + scene_path + " (another resolution or scene: " +
                     std::to_string(n) + " parameter" + (n > 1 ? "s differ: " : " differs: ") +
                     diff + "); calibrate for this scene with `ccnbd dem calibrate "
                     "--strength-scene " + scene_path + " --material-out FILE`");
}
} // namespace ccnbd::dem
