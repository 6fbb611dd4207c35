// ccnbd validate: the FEM (J and K_I domain integrals, compliance G) against closed-form answers
// (fem/include/ccnbd/fem/validation.hpp): computed value, reference, error and tolerance per case.
#include "commands.hpp"

#include "ccnbd/core/log.hpp"
#include "ccnbd/core/output.hpp"
#include "ccnbd/fem/elasticity.hpp"
#include "ccnbd/fem/validation.hpp"

#include <filesystem>
#include <iomanip>
#include <iostream>
#include <stdexcept>

namespace ccnbd::cli
{
namespace
{
void add_validate(CLI::App& app, Common& common)
{
  struct Options
  {
    int         level = 1;
    std::string out   = "validate-out";
  };
  auto  opt = std::make_shared<Options>();
  auto* cmd = app.add_subcommand(
      "validate",
      "Method validation of the FEM: penny-shaped crack (Sneddon), edge crack (Tada), cracked "
      "Brazilian disc (small-crack limit), front-integrated J vs compliance G, E- and "
      "load-scaling. "
      "Prints computed and reference values, the error and the tolerance of each case; exit "
      "status 1 if any case is outside its tolerance.");
  cmd->add_option("--level", opt->level, "mesh level: 0 coarse (as the tests), 1 default, 2 fine")
      ->check(CLI::Range(0, 2));
  cmd->add_option("-o,--out", opt->out, "folder for the meshes and validation.json");
  cmd->callback(
      [opt, &common]
      {
        fem::ensure_mpi();
        const auto cases =
            fem::validate_all(opt->level, (std::filesystem::path(opt->out) / "meshes").string());
        nlohmann::json j;
        int            failed = 0;
        for (const auto& c : cases)
        {
          failed += c.pass ? 0 : 1;
          if (fem::mpi_rank() == 0)
            std::cout << std::left << std::setw(64) << c.name << " computed "
                      << std::setprecision(6) << c.computed << "  reference " << c.expected
                      << "  error " << std::fixed << std::setprecision(3) << 100 * c.error
                      << " %  tolerance " << 100 * c.tolerance << " %  "
                      << (c.pass ? "PASS" : "FAIL") << "  (" << c.n_dofs << " DoFs, "
                      << std::setprecision(1) << c.wall_s << " s)" << std::defaultfloat
                      << "\n      reference: " << c.reference
                      << (c.detail.empty() ? "" : "; " + c.detail) << "\n";
          j["cases"].push_back({{"name", c.name},
                                {"reference", c.reference},
                                {"computed", c.computed},
                                {"expected", c.expected},
                                {"relative_error", c.error},
                                {"tolerance", c.tolerance},
                                {"pass", c.pass},
                                {"dofs", c.n_dofs},
                                {"wall_s", c.wall_s},
                                {"detail", c.detail}});
        }
        j["level"] = opt->level;
        if (fem::mpi_rank() == 0)
          write_json_summary((std::filesystem::path(opt->out) / "validation.json").string(),
                             j,
                             common.command_line);
        if (failed > 0)
          throw std::runtime_error(std::to_string(failed) +
                                   " validation case(s) outside tolerance");
      });
}
} // namespace

static const Registrar registrar("41-validate", add_validate);
} // namespace ccnbd::cli
