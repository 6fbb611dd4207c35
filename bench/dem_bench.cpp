// DEM speed benchmark (issue 5): the time loop of a fixed scene (default: the uniform coarse C-8
// packing, data/scenes/ccnbd-c8-level1.toml: 1.20-1.34 mm, kerf 2.8 mm, the packing the report's
// ccnbd-c8-coarse.toml had before it took fine particles in the ligament band, so that speeds
// stay comparable with the earlier measurements) for a fixed number of steps from the start of
// loading, at 1 and 2 threads side by side. Counters: particle_steps/s (particles x steps per wall
// second) and bond_updates/s (bonds x steps per wall second), and particle_steps/cpu_s (per second
// of CPU time of all threads of the process: the figure that survives a shared machine, where the
// wall rate measures the load of the others). The packing is built once, outside the timing.
//
//   build-x/bench/dem_bench [--scene FILE] [--from CHECKPOINT] [--steps N] [--threads-max T]
//                           [--write-esys-geo FILE] [benchmark flags]
//
// --from: each iteration starts from the state of a checkpoint that `ccnbd dem run` wrote for
// the same scene (OUT/checkpoints/step_*.bin; the scene is still packed, for the arrays; a
// checkpoint of other scene parameters is refused): the loop where bonds break and cracks open,
// not only the elastic start.
//
// --write-esys-geo: also writes the packing (positions, radii, ids, the bond list) as an
// ESyS-Particle LSMGeometry 1.2 file (bench/esys/GEOMETRY_FORMAT.md), for the side-by-side run of
// bench/esys-side-by-side.sh on the same particles and bonds.
//
// Results do not depend on the thread count (tested in tests/dem); only the speed does.
#include "ccnbd/dem/run.hpp"
#include "ccnbd/dem/scene.hpp"
#include "ccnbd/dem/simulation.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <ctime>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

namespace
{
std::string scene_path = CCNBD_SOURCE_DIR "/data/scenes/ccnbd-c8-level1.toml";
long        n_steps    = 1000;
std::string from_path; ///< checkpoint to start each iteration from (empty: the scene's start)

double process_cpu_seconds()
{
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

const ccnbd::dem::Scene& scene()
{
  static const ccnbd::dem::Scene s = ccnbd::dem::read_scene(scene_path);
  return s;
}

const ccnbd::dem::Specimen3D& specimen()
{
  static std::unique_ptr<ccnbd::dem::Specimen3D> s;
  if (!s)
  {
    s = std::make_unique<ccnbd::dem::Specimen3D>(ccnbd::dem::build_specimen(scene(), 2));
    std::cerr << "dem_bench: " << scene_path << ": " << s->particles.size() << " particles, "
              << s->bonds.size() << " bonds, " << n_steps << " steps per iteration\n";
  }
  return *s;
}

// The packing as an ESyS-Particle geometry file: every particle (x y z radius id tag 0), every
// intact bond (id_i id_j tag 1), the bounding box padded by two largest radii. Returns the
// number of bonds written and the largest |gap| / (r_i + r_j) of a bonded pair (ESyS's bond is
// unstressed only at contact).
struct EsysGeo
{
  std::size_t bonds   = 0;
  double      max_gap = 0;
};
EsysGeo write_esys_geo(const ccnbd::dem::Specimen3D& sp, const std::string& path)
{
  const auto& p = sp.particles;
  const auto& b = sp.bonds;
  double      lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300}, rmax = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
  {
    const double x[3] = {p.pos[i].x, p.pos[i].y, p.pos[i].z};
    for (int d = 0; d < 3; ++d)
      lo[d] = std::min(lo[d], x[d]), hi[d] = std::max(hi[d], x[d]);
    rmax = std::max(rmax, p.radius[i]);
  }
  std::ofstream out(path);
  if (!out)
    throw std::runtime_error("--write-esys-geo: cannot write " + path);
  out.precision(17);
  out << "LSMGeometry 1.2\nBoundingBox";
  for (int d = 0; d < 3; ++d)
    out << ' ' << lo[d] - 2 * rmax;
  for (int d = 0; d < 3; ++d)
    out << ' ' << hi[d] + 2 * rmax;
  out << "\nPeriodicBoundaries 0 0 0\nDimension 3D\nBeginParticles\nSimple\n" << p.size() << "\n";
  for (std::size_t i = 0; i < p.size(); ++i)
    out << p.pos[i].x << ' ' << p.pos[i].y << ' ' << p.pos[i].z << ' ' << p.radius[i] << ' '
        << p.id[i] << " 0\n";
  std::size_t n_intact = 0;
  for (std::size_t k = 0; k < b.size(); ++k)
    n_intact += b.intact[k] ? 1 : 0;
  out << "EndParticles\nBeginConnect\n" << n_intact << "\n";
  double worst = 0;
  for (std::size_t k = 0; k < b.size(); ++k)
  {
    if (!b.intact[k])
      continue;
    const auto   i = static_cast<std::size_t>(b.i[k]), j = static_cast<std::size_t>(b.j[k]);
    const double d = std::hypot(p.pos[i].x - p.pos[j].x, p.pos[i].y - p.pos[j].y,
                                p.pos[i].z - p.pos[j].z);
    worst = std::max(worst, std::fabs(d - p.radius[i] - p.radius[j]) / (p.radius[i] + p.radius[j]));
    out << p.id[i] << ' ' << p.id[j] << " 1\n";
  }
  out << "EndConnect\n";
  if (!out)
    throw std::runtime_error("--write-esys-geo: writing " + path + " failed");
  return {n_intact, worst};
}

// The state of the --from checkpoint (dem::load_run_checkpoint: the scene's hash is checked).
void load_from(ccnbd::dem::Simulation& sim, int threads)
{
  ccnbd::dem::load_run_checkpoint(from_path, scene(), sim, "--from");
  sim.set_threads(threads);
}

void BM_DemTimeLoop(benchmark::State& state)
{
  const auto& sp      = specimen();
  auto        options = sp.options;
  options.threads     = static_cast<int>(state.range(0));
  double particle_steps = 0, bond_updates = 0, cpu = 0;
  for (auto _ : state)
  {
    state.PauseTiming();
    ccnbd::dem::Simulation sim(sp.particles, sp.bonds, sp.contact, options, sp.platens);
    if (!from_path.empty())
      load_from(sim, options.threads);
    state.ResumeTiming();
    const double c0 = process_cpu_seconds();
    sim.run(n_steps);
    cpu += process_cpu_seconds() - c0;
    benchmark::DoNotOptimize(sim.books().work);
    particle_steps += static_cast<double>(sim.particles().size()) * n_steps;
    bond_updates += static_cast<double>(sim.bonds().size()) * n_steps;
  }
  state.counters["particle_steps/s"] =
      benchmark::Counter(particle_steps, benchmark::Counter::kIsRate);
  state.counters["bond_updates/s"] = benchmark::Counter(bond_updates, benchmark::Counter::kIsRate);
  state.counters["particle_steps/cpu_s"] = cpu > 0 ? particle_steps / cpu : 0.0;
  state.counters["particles"]      = static_cast<double>(sp.particles.size());
}
} // namespace

int main(int argc, char** argv)
{
  benchmark::Initialize(&argc, argv);
  int         threads_max = 2;
  std::string esys_geo;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a == "--scene" && i + 1 < argc)
      scene_path = argv[++i];
    else if (a == "--from" && i + 1 < argc)
      from_path = argv[++i];
    else if (a == "--steps" && i + 1 < argc)
      n_steps = std::atol(argv[++i]);
    else if (a == "--threads-max" && i + 1 < argc)
      threads_max = std::atoi(argv[++i]);
    else if (a == "--write-esys-geo" && i + 1 < argc)
      esys_geo = argv[++i];
    else
    {
      std::cerr << "dem_bench: unknown argument '" << a
                << "' (valid: --scene FILE, --from CHECKPOINT, --steps N >= 1, "
                   "--threads-max T >= 1, --write-esys-geo FILE, and the --benchmark_* flags)\n";
      return 2;
    }
  }
  if (n_steps < 1 || threads_max < 1)
  {
    std::cerr << "dem_bench: --steps " << n_steps << ", --threads-max " << threads_max
              << " (valid: both >= 1)\n";
    return 2;
  }
  try
  {
    specimen();
    if (!esys_geo.empty())
    {
      const EsysGeo geo = write_esys_geo(specimen(), esys_geo);
      std::cerr << "dem_bench: wrote " << esys_geo << " (" << specimen().particles.size()
                << " particles, " << geo.bonds << " bonds; largest bonded gap "
                << 100 * geo.max_gap << " % of r_i + r_j)\n";
    }
    if (!from_path.empty()) // a bad checkpoint stops here, before any timing
    {
      const auto&            sp = specimen();
      ccnbd::dem::Simulation probe(sp.particles, sp.bonds, sp.contact, sp.options, sp.platens);
      load_from(probe, 1);
    }
  }
  catch (const std::exception& e)
  {
    std::cerr << "dem_bench: " << e.what() << "\n";
    return 2;
  }
  auto* b = benchmark::RegisterBenchmark("DemTimeLoop/threads", BM_DemTimeLoop);
  for (int t = 1; t <= threads_max; ++t)
    b->Arg(t);
  b->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
