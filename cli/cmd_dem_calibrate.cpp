// ccnbd dem calibrate: scales the bond strengths and the moduli of two scenes until the strength
// scene (the C-8 CCNBD test) gives the target P_max and the modulus scene (the UCS cylinder) the
// target E (optionally nu through the stiffness ratios); docs/dem-calibration.md.
#include "commands.hpp"

#include "ccnbd/core/error.hpp"
#include "ccnbd/fem/elasticity.hpp"
#include "ccnbd/pipeline/ensemble.hpp"
#include "ccnbd/core/log.hpp"
#include "ccnbd/core/reference.hpp"
#include "ccnbd/core/specimen.hpp"
#include "ccnbd/dem/calibrate.hpp"
#include "ccnbd/dem/scene.hpp"

#include <cstdio>
#include <filesystem>

namespace ccnbd::cli
{
namespace
{
struct CalibrateArgs
{
  dem::CalibrationOptions o;
  double                  E_GPa = 0;
  bool                    pmax_from_specimen = false;
  std::string             reference;
};

void add_calibrate(CLI::App& dem, Common& common)
{
  auto  a   = std::make_shared<CalibrateArgs>();
  auto* cmd = dem.add_subcommand(
      "calibrate",
      "Calibrate the bonded-particle material (Sect. 4.1): scale the bond strengths until the "
      "strength scene gives the target P_max, the bond and contact moduli until the modulus (UCS) "
      "scene gives the target E, optionally the stiffness ratios for nu; a secant method on the "
      "logarithms, a bounded number of iterations. Writes calibration.csv and calibration.json "
      "(every iteration) and, when converged, calibrated_scene_*.toml; exit 1 when it does not "
      "converge. Under mpirun the runs of an iteration (its seeds, the modulus scene) are shared "
      "out over the ranks, with the same result; finished runs are reused by a repeated call.");
  cmd->add_option("--strength-scene", a->o.strength_scene, "scene whose peak force is calibrated")
      ->check(CLI::ExistingFile);
  cmd->add_option("--modulus-scene", a->o.modulus_scene, "UCS scene whose E (and nu) is calibrated")
      ->check(CLI::ExistingFile);
  cmd->add_option("-o,--out", a->o.out_dir, "output folder")->required();
  cmd->add_option("--target-pmax", a->o.targets.peak_force, "target peak force of the strength scene [N]")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--target-pmax-from-specimen",
                a->pmax_from_specimen,
                "target P_max = the Pmax_N of the strength scene's specimen in its specimen file");
  cmd->add_option("--target-E", a->E_GPa, "target Young's modulus of the modulus scene [GPa]")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--target-nu", a->o.targets.poisson_ratio, "target Poisson's ratio (needs the "
                  "run's summary key poisson_ratio)")
      ->check(CLI::Range(0.001, 0.499));
  cmd->add_option("--reference",
                  a->reference,
                  "reference-value file (data/reference-kic.csv): targets E = dem_E_ucs and, "
                  "unless --target-nu is given, none for nu")
      ->check(CLI::ExistingFile);
  cmd->add_option("--tolerance", a->o.tolerance, "relative tolerance of every target")
      ->check(CLI::Range(1e-4, 0.5))
      ->capture_default_str();
  cmd->add_option("--max-iterations", a->o.max_iterations, "most iterations (runs of the scenes)")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  cmd->add_option("--start-strength", a->o.start.strength, "initial strength factor")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--start-modulus", a->o.start.modulus, "initial modulus factor")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--start-ratio", a->o.start.ratio, "initial stiffness-ratio factor")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--seeds",
                  a->o.seeds,
                  "packing seeds of the strength scene per iteration (its seed and the next "
                  "ones): P_max is their mean")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  cmd->add_option("--stop-force-fraction", a->o.stop_force_fraction,
                  "runs stop below this fraction of the peak after it")
      ->check(CLI::Range(0.05, 0.99))
      ->capture_default_str();
  cmd->add_option("--material-out",
                  a->o.material_out,
                  "when converged, also write the calibrated material file (the scaled keys, the "
                  "scenes' identity, targets, residuals, iterations; `ccnbd report --dem-material`)");
  cmd->add_option("-t,--threads", a->o.threads, "OpenMP threads")->check(CLI::Range(1, 1024));
  cmd->callback(
      [a, &common]
      {
        auto& o        = a->o;
        o.command_line = common.command_line;
        if (a->pmax_from_specimen)
        {
          if (o.strength_scene.empty())
            throw InputError("--target-pmax-from-specimen needs --strength-scene");
          const auto s = dem::read_scene(o.strength_scene);
          namespace fs = std::filesystem;
          fs::path sp  = s.params.text("scene.specimens");
          if (sp.is_relative())
            sp = fs::path(o.strength_scene).parent_path() / sp;
          for (const auto& x : read_specimens(sp.string()).specimens)
            if (x.name == s.specimen_name)
              o.targets.peak_force = x.Pmax;
          if (!(o.targets.peak_force > 0))
            throw InputError(sp.string() + ": specimen '" + s.specimen_name + "' has no Pmax_N");
        }
        if (a->E_GPa > 0)
          o.targets.youngs_modulus = 1e9 * a->E_GPa;
        else if (!a->reference.empty())
        {
          const auto ref = read_reference_values(a->reference);
          const auto it  = ref.find("dem_E_ucs");
          if (it == ref.end())
            throw InputError(a->reference + ": no quantity 'dem_E_ucs'");
          o.targets.youngs_modulus = it->second.value;
        }
        // Under mpirun the runs of each iteration (its seeds, the modulus scene) are shared out
        // over the ranks; rank 0 writes the logs and files.
        if (fem::mpi_size() > 1)
        {
          o.map = [](std::size_t n, const std::function<nlohmann::json(std::size_t)>& run)
          { return pipeline::map_over_ranks(n, run, "calibration runs"); };
          o.primary = fem::mpi_rank() == 0;
        }
        const auto r = dem::calibrate(o);
        if (!o.primary)
          return;
        const auto& L = r.iterations.back();
        std::printf("converged in %zu iterations: strength factor %.5g, modulus factor %.5g, "
                    "ratio factor %.5g; P_max %.6g N, E %.6g Pa\n",
                    r.iterations.size(), r.factors.strength, r.factors.modulus, r.factors.ratio,
                    L.response.peak_force, L.response.youngs_modulus);
        log::info("wrote " + o.out_dir + "/calibration.json" +
                  (o.material_out.empty() ? "" : " and " + o.material_out));
      });
}
} // namespace

static const SubRegistrar reg("dem", "30-calibrate", add_calibrate);
} // namespace ccnbd::cli
