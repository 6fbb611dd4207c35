// ccnbd mesh: a gmsh mesh of a CCNBD specimen (1/8, 1/4, half or full model) with the notch
// alone, a straight-through crack at a/R, or a curved front from a CSV polyline; writes
// <out>/<name>.msh, its JSON sidecar <name>.json and the used parameters <name>-parameters.toml.
#include "commands.hpp"

#include "ccnbd/core/error.hpp"
#include "ccnbd/core/log.hpp"
#include "ccnbd/core/output.hpp"
#include "ccnbd/core/specimen.hpp"
#include "ccnbd/meshes/ccnbd_mesh.hpp"
#include "ccnbd/meshes/mesh_info.hpp"

#include <cstdio>

namespace ccnbd::cli
{
namespace
{
std::string number(double v)
{
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

void add_mesh(CLI::App& app, Common& common)
{
  struct Options
  {
    std::string specimens, specimen, model, front, parameters, out, name = "ccnbd";
    double      alpha = 0, h_front = 0, h_global = 0, load_half_width = 0, kerf = -1;
    bool        notch = false;
  };
  auto  opt = std::make_shared<Options>();
  auto* cmd = app.add_subcommand(
      "mesh",
      "gmsh (OpenCASCADE) tetrahedral mesh of a CCNBD specimen for fem/ (docs/meshes.md): the "
      "1/8 model by default (symmetric fronts), or quarter/half/full; the notch alone "
      "(--notch), a straight-through crack (--crack-length-alpha a/R) or a curved front "
      "(--front CSV of x_m,z_m or x_mm,z_mm in the crack plane). Writes <out>/<name>.msh (MSH "
      "4.1), "
      "<name>.json (sidecar: tags, front, crack area, counts, quality, time) and "
      "<name>-parameters.toml.");
  cmd->add_option("-s,--specimens", opt->specimens, "specimen CSV file")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--specimen",
                  opt->specimen,
                  "specimen name in the file (may be omitted if the file has one)");
  cmd->add_option("--model", opt->model, "eighth (default), quarter, half or full");
  auto* alpha = cmd->add_option("--crack-length-alpha",
                                opt->alpha,
                                "straight-through crack at a = alpha*R, alpha0 < alpha < alpha1");
  auto* front = cmd->add_option("--front", opt->front, "front polyline CSV (docs/meshes.md)")
                    ->check(CLI::ExistingFile);
  auto* notch = cmd->add_flag("--notch", opt->notch, "the chevron notch alone (no crack growth)");
  alpha->excludes(front)->excludes(notch);
  front->excludes(notch);
  cmd->add_option("--h-front", opt->h_front, "element size at the front [mm]");
  cmd->add_option("--h-global", opt->h_global, "far-field element size [mm]");
  cmd->add_option(
      "--load-half-width", opt->load_half_width, "half-width of the load patch on the rim [mm]");
  cmd->add_option("--kerf-width", opt->kerf, "full width of the saw slot [mm] (0: no width)");
  cmd->add_option("-p,--parameters",
                  opt->parameters,
                  "mesh parameter file ([mesh] section, SI units); options override it")
      ->check(CLI::ExistingFile);
  cmd->add_option("-o,--out", opt->out, "output folder")->required();
  cmd->add_option("--name", opt->name, "file name stem (default ccnbd)");
  cmd->callback(
      [opt, &common, alpha, front, notch]
      {
        const auto  set    = read_specimens(opt->specimens);
        const auto* chosen = static_cast<const Specimen*>(nullptr);
        chosen = opt->specimen.empty() && set.specimens.size() == 1
                     ? &set.specimens.front()
                     : &set.find(opt->specimen, "--specimen");
        const auto g = meshes::ChevronGeometry::of(*chosen);
        ParameterSet p = meshes::ccnbd_mesh_parameters();
        if (!opt->parameters.empty())
          p.parse_file(opt->parameters);
        if (!opt->model.empty())
          p.set("mesh.model", opt->model, "--model");
        if (opt->h_front != 0)
          p.set("mesh.h_front", number(1e-3 * opt->h_front), "--h-front");
        if (opt->h_global != 0)
          p.set("mesh.h_global", number(1e-3 * opt->h_global), "--h-global");
        if (opt->load_half_width != 0)
          p.set("mesh.load_half_width", number(1e-3 * opt->load_half_width), "--load-half-width");
        if (opt->kerf >= 0)
          p.set("mesh.kerf_width", number(1e-3 * opt->kerf), "--kerf-width");
        auto r = meshes::mesh_request(p, g);
        if (*alpha)
        {
          r.crack        = meshes::CrackKind::straight;
          r.crack_length = opt->alpha * g.R;
        }
        else if (*front)
        {
          r.crack        = meshes::CrackKind::polyline;
          r.front        = meshes::read_front_csv(opt->front);
          r.front_source = opt->front;
        }
        else if (*notch)
          r.crack = meshes::CrackKind::notch;
        else
          throw CLI::RequiredError("--crack-length-alpha, --front or --notch");
        r.msh_path      = opt->out + "/" + opt->name + ".msh";
        r.command_line  = common.command_line;
        const auto info = meshes::generate_ccnbd_mesh(r);
        write_file_atomic(opt->out + "/" + opt->name + "-parameters.toml", p.to_string());
        std::printf("%s: %s model, %s crack: %zu tets, %zu nodes, crack area %.6g mm^2 (exact "
                    "%.6g), front length %.6g mm (exact %.6g), quality %.3f..%.3f, %.2f s\n",
                    chosen->name.c_str(),
                    meshes::to_string(info.model).c_str(),
                    info.crack_kind.c_str(),
                    info.n_tets,
                    info.n_nodes,
                    info.crack_area * 1e6,
                    info.crack_area_exact * 1e6,
                    info.front_length * 1e3,
                    info.front_length_exact * 1e3,
                    info.quality_min,
                    info.quality_max,
                    info.generation_time_s);
        log::info("wrote " + meshes::sidecar_path(r.msh_path) + " and " + opt->name +
                  "-parameters.toml");
      });
}
} // namespace

static const Registrar registrar("15-mesh", add_mesh);
} // namespace ccnbd::cli
