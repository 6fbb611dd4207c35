#include "ccnbd/core/dem_run_contract.hpp"
#include "ccnbd/core/hash.hpp"
#include "ccnbd/dem/run.hpp"

#include "ccnbd/core/error.hpp"
#include "ccnbd/core/log.hpp"
#include "ccnbd/core/output.hpp"
#include "ccnbd/dem/checkpoint_io.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace ccnbd::dem
{
namespace fs = std::filesystem;

namespace
{
std::string checkpoint_name(long step)
{
  char buf[64];
  std::snprintf(buf, sizeof buf, "step_%010ld.bin", step);
  return buf;
}

void write_checkpoint(const std::string&         path,
                      std::uint64_t              hash,
                      const Simulation&          sim,
                      const std::vector<Sample>& samples)
{
  // Version 3: the FNV-1a 64 checksum of every byte before it closes the file.
  write_file_atomic(path,
                    [&](std::ostream& os)
                    {
                      io::HashingWriter hw(os.rdbuf());
                      std::ostream      hs(&hw);
                      io::put_header(hs, "ccnbd-dem-run", 3);
                      io::put_pod(hs, hash);
                      sim.save(hs);
                      io::put_vec(hs, samples);
                      hs.flush();
                      io::put_pod(os, hw.digest());
                    });
}

// `option` names the command-line option in the messages.
void read_checkpoint(const std::string&   path,
                     std::uint64_t        hash,
                     Simulation&          sim,
                     std::vector<Sample>& samples,
                     const std::string&   option = "--resume")
{
  std::ifstream is(path, std::ios::binary);
  if (!is)
    throw InputError(option + ": cannot open checkpoint '" + path + "'");
  try
  {
    io::HashingReader hr(is.rdbuf());
    std::istream      hs(&hr);
    io::get_header(hs, "ccnbd-dem-run", 3);
    std::uint64_t h = 0;
    io::get_pod(hs, h);
    if (h != hash)
      throw InputError(option + ": checkpoint '" + path +
                       "' was written for a different scene (parameters differ)");
    sim.load(hs);
    io::get_vec(hs, samples);
    // A flipped byte can still parse (a position, a force): the checksum refuses it before the
    // run would blow up with NaNs and a misleading diagnosis (the caller stops on the error).
    const std::uint64_t computed = hr.digest();
    std::uint64_t       stored   = 0;
    io::get_pod(hs, stored);
    if (stored != computed)
      throw InputError(option + ": checkpoint '" + path +
                       "' is corrupted (its checksum does not match its contents)");
  }
  catch (const InputError&)
  {
    throw;
  }
  catch (const std::exception& e)
  {
    throw InputError(option + ": '" + path + "': " + e.what());
  }
}

/// Replay checkpoints for the snapshots (docs/dem-model.md Sect. 9): the snapshot targets (the
/// first rows reaching 60, 75, 90, 95, 100 % of the peak, post-peak 95 %) are known only after the
/// run, so they are replayed from the nearest earlier checkpoint. Between the regular checkpoints
/// a state is written every run.snapshot_checkpoint_interval steps into checkpoints/replay/ and
/// pruned as the peak grows: every target lies at or after the first row reaching 60 % of the
/// running peak (the final peak is not smaller), so a replay checkpoint before the last one at or
/// before that row is never the nearest one to a target and is removed.
struct ReplayCheckpoints
{
  std::vector<long> steps;      ///< replay checkpoints on disk, ascending
  std::size_t       first60 = 0; ///< first sample reaching 60 % of the running peak
};

void write_replay_checkpoint(const fs::path&            dir,
                             std::uint64_t              hash,
                             const Simulation&          sim,
                             const std::vector<Sample>& samples,
                             double                     peak,
                             ReplayCheckpoints&         st)
{
  write_checkpoint((dir / checkpoint_name(sim.steps())).string(), hash, sim, samples);
  st.steps.push_back(sim.steps());
  while (st.first60 < samples.size() && samples[st.first60].force < 0.6 * peak)
    ++st.first60;
  if (st.first60 >= samples.size())
    return;
  const long  s60  = samples[st.first60].step;
  std::size_t keep = 0; // index of the last replay checkpoint at or before s60
  for (std::size_t k = 0; k < st.steps.size(); ++k)
    if (st.steps[k] <= s60)
      keep = k;
  for (std::size_t k = 0; k < keep; ++k)
    fs::remove(dir / checkpoint_name(st.steps[k]));
  st.steps.erase(st.steps.begin(), st.steps.begin() + static_cast<std::ptrdiff_t>(keep));
}

// Strain gauges on a UCS cylinder (axis x, docs/dem-model.md Sect. 9). Lateral strain: the mean
// radial displacement over the mean radius of the mantle particles (radial distance
// > R - 2 r_max) in the middle half |x| < L/4 (extension positive). Axial strain: the mean x
// displacement of the particles in the slab L/8 < x < 3L/8 minus that of the slab
// -3L/8 < x < -L/8, over the distance of the slabs' centroids (shortening positive), away from
// the platens' contact layers.
void ucs_gauges(const ParticleStore& p, double R, double L, double r_max, Sample& s)
{
  double du = 0, r0 = 0, ux[2] = {0, 0}, x0[2] = {0, 0};
  long   nx[2] = {0, 0};
  for (std::size_t i = 0; i < p.size(); ++i)
  {
    const Vec3&  a  = p.pos0[i];
    const double ra = std::hypot(a.y, a.z);
    if (std::fabs(a.x) > 0.125 * L && std::fabs(a.x) < 0.375 * L)
    {
      const int side = a.x > 0;
      ux[side] += p.pos[i].x - a.x;
      x0[side] += a.x;
      ++nx[side];
    }
    if (ra < R - 2 * r_max || std::fabs(a.x) > 0.25 * L)
      continue;
    du += std::hypot(p.pos[i].y, p.pos[i].z) - ra;
    r0 += ra;
  }
  s.lateral_strain = r0 > 0 ? du / r0 : 0.0;
  if (nx[0] > 0 && nx[1] > 0)
    s.gauge_strain =
        -(ux[1] / nx[1] - ux[0] / nx[0]) / (x0[1] / nx[1] - x0[0] / nx[0]);
}

// Least-squares slope of y over x.
double slope(const std::vector<double>& x, const std::vector<double>& y)
{
  const double n = static_cast<double>(x.size());
  double       sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t k = 0; k < x.size(); ++k)
  {
    sx += x[k];
    sy += y[k];
    sxx += x[k] * x[k];
    sxy += x[k] * y[k];
  }
  const double den = n * sxx - sx * sx;
  return den != 0 ? (n * sxy - sx * sy) / den : 0.0;
}

std::string g(double v)
{
  std::ostringstream os;
  os << std::setprecision(12) << v;
  return os.str();
}
// The start of a VTU file of points, each its own VTK_VERTEX cell, up to the point data.
void vertex_cloud_header(std::ostream& os, const std::vector<Vec3>& points)
{
  const std::size_t n = points.size();
  os << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\">\n"
        "<UnstructuredGrid><Piece NumberOfPoints=\""
     << n << "\" NumberOfCells=\"" << n << "\">\n<Points><DataArray type=\"Float64\" "
     << "NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (const auto& x : points)
    os << x.x << ' ' << x.y << ' ' << x.z << '\n';
  os << "</DataArray></Points>\n<Cells><DataArray type=\"Int64\" Name=\"connectivity\" "
        "format=\"ascii\">\n";
  for (std::size_t i = 0; i < n; ++i)
    os << i << '\n';
  os << "</DataArray><DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < n; ++i)
    os << i + 1 << '\n';
  os << "</DataArray><DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < n; ++i)
    os << "1\n";
  os << "</DataArray></Cells>\n";
}
} // namespace

std::string particles_vtu(const Simulation& sim)
{
  const ParticleStore& p   = sim.particles();
  const auto           dmg = sim.damage();
  const std::size_t    n   = p.size();
  std::ostringstream   os;
  os << std::setprecision(9);
  vertex_cloud_header(os, p.pos);
  os << "<PointData Scalars=\"radius_m\">\n";
  auto scalar = [&](const char* name, auto get)
  {
    os << "<DataArray type=\"Float64\" Name=\"" << name << "\" format=\"ascii\">\n";
    for (std::size_t i = 0; i < n; ++i)
      os << get(i) << '\n';
    os << "</DataArray>\n";
  };
  auto vector = [&](const char* name, auto get)
  {
    os << "<DataArray type=\"Float64\" Name=\"" << name
       << "\" NumberOfComponents=\"3\" format=\"ascii\">\n";
    for (std::size_t i = 0; i < n; ++i)
    {
      const Vec3 v = get(i);
      os << v.x << ' ' << v.y << ' ' << v.z << '\n';
    }
    os << "</DataArray>\n";
  };
  scalar("radius_m", [&](std::size_t i) { return p.radius[i]; });
  scalar("id", [&](std::size_t i) { return static_cast<double>(p.id[i]); });
  scalar("damage", [&](std::size_t i) { return dmg[i]; });
  vector("velocity_m_per_s", [&](std::size_t i) { return p.vel[i]; });
  vector("displacement_m", [&](std::size_t i) { return p.pos[i] - p.pos0[i]; });
  os << "</PointData>\n</Piece></UnstructuredGrid>\n</VTKFile>\n";
  return os.str();
}

std::string cracks_vtu(const std::vector<AeEvent>& ev)
{
  const std::size_t  n = ev.size();
  std::ostringstream os;
  os << std::setprecision(9);
  std::vector<Vec3> points;
  for (const auto& e : ev)
    points.push_back(e.position);
  vertex_cloud_header(os, points);
  os << "<PointData Scalars=\"mode\">\n";
  os << "<DataArray type=\"Int32\" Name=\"mode\" format=\"ascii\">\n";
  for (const auto& e : ev)
    os << e.mode << '\n';
  os << "</DataArray>\n<DataArray type=\"Int64\" Name=\"step\" format=\"ascii\">\n";
  for (const auto& e : ev)
    os << e.step << '\n';
  os << "</DataArray>\n<DataArray type=\"Float64\" Name=\"energy_J\" format=\"ascii\">\n";
  for (const auto& e : ev)
    os << e.energy << '\n';
  os << "</DataArray>\n</PointData>\n</Piece></UnstructuredGrid>\n</VTKFile>\n";
  return os.str();
}

void load_run_checkpoint(const std::string& path,
                         const Scene&       scene,
                         Simulation&        sim,
                         const std::string& option)
{
  std::vector<Sample> samples;
  read_checkpoint(path, fnv1a64(scene.params.to_string()), sim, samples, option);
}

namespace
{
// The snapshots (docs/dem-model.md Sect. 9): VTU at 60, 75, 90, 95 and 100 % of the peak and
// at 95 % after it, by deterministic replay from the checkpoints (the targets are known only
// after the run) into `replay`: any simulation of this scene, as every replay starts by loading
// a checkpoint; run_scene passes its own, once the summary has read it, so that no second copy
// of the state is needed. Returns the snapshot records of summary.json.
nlohmann::json write_snapshots(Simulation&                replay,
                               const std::vector<Sample>& samples,
                               std::size_t                ipk,
                               std::uint64_t              hash,
                               const fs::path&            out,
                               const fs::path&            ckdir,
                               const fs::path&            rpdir)
{
  const Sample& pk = samples[ipk];
  nlohmann::json snaps = nlohmann::json::array();
  if (pk.force > 0)
  {
    std::vector<std::pair<std::string, long>> targets;
    const double                              fr[] = {0.60, 0.75, 0.90, 0.95};
    const char*                               nm[] = {"pre060", "pre075", "pre090", "pre095"};
    for (int f = 0; f < 4; ++f)
      for (std::size_t k = 0; k <= ipk; ++k)
        if (samples[k].force >= fr[f] * pk.force)
        {
          targets.push_back({nm[f], samples[k].step});
          break;
        }
    targets.push_back({"peak100", pk.step});
    for (std::size_t k = ipk; k < samples.size(); ++k)
      if (samples[k].force <= 0.95 * pk.force)
      {
        targets.push_back({"post095", samples[k].step});
        break;
      }
    std::vector<std::pair<long, fs::path>> cks; // regular and replay checkpoints by step
    for (const auto& dir : {ckdir, rpdir})
      if (fs::exists(dir))
        for (const auto& e : fs::directory_iterator(dir))
        {
          long       s    = -1;
          const auto name = e.path().filename().string();
          if (std::sscanf(name.c_str(), "step_%ld.bin", &s) == 1 && name.size() == 19)
            cks.push_back({s, e.path()});
        }
    std::sort(cks.begin(), cks.end());
    std::vector<Sample> dummy;
    bool                loaded = false;
    std::ostringstream  pvd, pvdc;
    for (const auto& [label, step] : targets)
    {
      long     best = -1;
      fs::path best_path;
      for (const auto& [c, path] : cks)
        if (c <= step)
        {
          best      = c;
          best_path = path;
        }
      if (best < 0)
        continue;
      if (!loaded || (best > replay.steps()))
      {
        read_checkpoint(best_path.string(), hash, replay, dummy);
        loaded = true;
      }
      if (replay.steps() > step)
        continue;
      const long from = replay.steps();
      while (replay.steps() < step)
        replay.step();
      const std::string f1 = "snapshots/particles_" + label + ".vtu";
      const std::string f2 = "snapshots/cracks_" + label + ".vtu";
      write_file_atomic((out / f1).string(), particles_vtu(replay));
      write_file_atomic((out / f2).string(), cracks_vtu(replay.events()));
      pvd << "<DataSet timestep=\"" << step << "\" file=\"" << f1 << "\"/>\n";
      pvdc << "<DataSet timestep=\"" << step << "\" file=\"" << f2 << "\"/>\n";
      const double ref = std::find_if(samples.begin(),
                                      samples.end(),
                                      [&](const Sample& s) { return s.step == step; })
                             ->force;
      if (replay.platen_force() != ref)
        log::warning("dem: replayed force at step " + std::to_string(step) +
                     " differs from the run (" + g(replay.platen_force()) + " vs " + g(ref) + ")");
      snaps.push_back({{"label", label},
                       {"step", step},
                       {"force_N", replay.platen_force()},
                       {"replayed_from_step", from}});
    }
    auto pvd_file = [](const std::string& body)
    {
      return "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n"
             "<Collection>\n" +
             body + "</Collection>\n</VTKFile>\n";
    };
    write_file_atomic((out / "particles.pvd").string(), pvd_file(pvd.str()));
    write_file_atomic((out / "cracks.pvd").string(), pvd_file(pvdc.str()));
  }
  return snaps;
}
} // namespace

namespace
{
/// The stop and the time split of the loading loop.
struct LoopResult
{
  std::string stop_reason = "max_steps";
  long        first_step  = 0; ///< the step the loop started at (after a resume: > 0)
  double      loop_s = 0, loop_cpu_s = 0;
};

/// The run folder's paths (core/dem_run_contract.hpp).
struct RunPaths
{
  fs::path out, ckdir, rpdir;
};

// Loading (docs/dem-model.md Sect. 6 and Eq. 18): steps until run.max_steps or until the force
// falls below run.stop_force_fraction of the peak after bonds broke; a sample every
// run.sample_interval steps, a checkpoint every run.checkpoint_interval, replay checkpoints for
// the snapshots in between.
LoopResult load_until_stop(Simulation&          sim,
                           const Scene&         scene,
                           const RunOptions&    opt,
                           const RunPaths&      paths,
                           std::uint64_t        hash,
                           std::vector<Sample>& samples)
{
  const ParameterSet& p            = scene.params;
  const long          max_steps    = opt.max_steps >= 0 ? opt.max_steps : p.integer("run.max_steps");
  const long          sample_every = p.integer("run.sample_interval");
  const long          ck_every     = p.integer("run.checkpoint_interval");
  const double        stop_frac    = p.real("run.stop_force_fraction");
  const bool          snapshots_on = p.text("run.snapshots") == "yes";
  const long          rp_every     = p.integer("run.snapshot_checkpoint_interval");
  double              peak         = 0;
  for (const auto& s : samples)
    peak = std::max(peak, s.force);
  LoopResult    res;
  res.first_step = sim.steps();
  log::Progress progress("dem", max_steps);
  auto          record = [&]
  {
    Sample s;
    s.step         = sim.steps();
    s.time         = sim.time();
    s.displacement = sim.platen_displacement();
    s.force        = sim.platen_force();
    s.force_left   = sim.platen_force_left();
    s.force_right  = sim.platen_force_right();
    s.books        = sim.books();
    s.broken       = sim.broken_bonds();
    if (scene.shape == SceneShape::ucs)
      ucs_gauges(sim.particles(), scene.R, scene.L, scene.material.radius_max, s);
    samples.push_back(s);
    peak = std::max(peak, s.force);
  };
  ReplayCheckpoints  replay_state;
  const auto         t_loop = std::chrono::steady_clock::now();
  const std::clock_t c_loop = std::clock(); // CPU time of all threads (shared machines)
  while (sim.steps() < max_steps)
  {
    sim.step();
    if (sim.steps() % sample_every == 0)
    {
      record();
      if (peak > 0 && sim.broken_bonds() > 0 && samples.back().force < stop_frac * peak)
      {
        res.stop_reason = "post-peak force below run.stop_force_fraction of the peak";
        break;
      }
    }
    if (sim.steps() % ck_every == 0)
      write_checkpoint((paths.ckdir / checkpoint_name(sim.steps())).string(), hash, sim, samples);
    else if (snapshots_on && sim.steps() % rp_every == 0)
      write_replay_checkpoint(paths.rpdir, hash, sim, samples, peak, replay_state);
    progress.update(sim.steps());
  }
  progress.finish();
  if (samples.empty() || samples.back().step != sim.steps())
    record();
  if (sim.ejected_particles() > 0)
    log::info("dem: " + std::to_string(sim.ejected_particles()) +
              " particles removed as loose fragments, E_ejected = " +
              std::to_string(sim.books().ejected) + " J (docs/dem-model.md, Loose fragments)");
  res.loop_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_loop).count();
  res.loop_cpu_s = static_cast<double>(std::clock() - c_loop) / CLOCKS_PER_SEC;
  write_checkpoint((paths.ckdir / checkpoint_name(sim.steps())).string(), hash, sim, samples);
  return res;
}

// The histories of the run folder (core/dem_run_contract.hpp): the scene as run, the force-
// displacement curve, the energy books (Eqs. 4-8) and the AE catalogue.
void write_histories(const fs::path&              out,
                     const ParameterSet&          p,
                     const std::vector<Sample>&   samples,
                     const std::vector<AeEvent>&  events)
{
  write_file_atomic((out / dem_run::used_parameters).string(), p.to_string());
  write_file_atomic((out / dem_run::force_displacement_csv).string(),
                    [&](std::ostream& os)
                    {
                      os << std::setprecision(12) << dem_run::force_displacement_header;
                      for (const auto& s : samples)
                        os << s.step << ',' << s.time << ',' << s.displacement << ',' << s.force
                           << ',' << s.force_left << ',' << s.force_right << ','
                           << s.lateral_strain << ',' << s.gauge_strain << '\n';
                    });
  write_file_atomic(
      (out / dem_run::energy_csv).string(),
      [&](std::ostream& os)
      {
        os << std::setprecision(12) << dem_run::energy_header;
        for (const auto& s : samples)
        {
          const auto& b = s.books;
          os << s.step << ',' << s.displacement << ',' << s.force << ',' << b.work << ','
             << b.contact << ',' << b.bond << ',' << b.kinetic << ',' << b.friction << ','
             << b.damping << ',' << b.broken << ',' << b.ejected << ',' << b.fracture() << ','
             << b.imbalance() << ',' << s.broken << '\n';
        }
      });
  write_file_atomic(
      (out / dem_run::ae_events_csv).string(),
      [&](std::ostream& os)
      {
        os << std::setprecision(12) << dem_run::ae_events_header;
        for (const auto& e : events)
          os << e.step << ',' << e.time << ',' << e.displacement << ',' << e.force << ','
             << e.position.x << ',' << e.position.y << ',' << e.position.z << ','
             << (e.mode == 1 ? "tensile" : "shear") << ',' << e.energy << ',' << e.id_i << ','
             << e.id_j << '\n';
      });
}

std::size_t peak_index(const std::vector<Sample>& samples)
{
  std::size_t ipk = 0;
  for (std::size_t k = 0; k < samples.size(); ++k)
    if (samples[k].force > samples[ipk].force)
      ipk = k;
  return ipk;
}

// AE near the crack plane at the peak: the ligament band |y| <= 3 r_max about y = 0
// (docs/dem-model.md Sect. 9); "near the platens": within 4 r_max of a platen's starting plane
// (crushing).
nlohmann::json ae_summary(const std::vector<AeEvent>& events,
                          const Sample&               pk,
                          const Scene&                scene,
                          const Platens&              platens0)
{
  const double band    = 3 * scene.material.radius_max;
  const double x_left0 = platens0.x_left, x_right0 = platens0.x_right;
  long         at_peak = 0, in_band = 0, near_platens = 0;
  for (const auto& e : events)
    if (e.step <= pk.step)
    {
      ++at_peak;
      in_band += std::fabs(e.position.y) <= band;
      near_platens += std::min(e.position.x - x_left0, x_right0 - e.position.x) <=
                      4 * scene.material.radius_max;
    }
  return {{"events", events.size()},
          {"events_up_to_peak", at_peak},
          {"band_half_width_m", band},
          {"fraction_in_band_at_peak", at_peak ? static_cast<double>(in_band) / at_peak : 0.0},
          {"fraction_near_platens_at_peak",
           at_peak ? static_cast<double>(near_platens) / at_peak : 0.0}};
}

// UCS: Young's modulus from the pre-peak slope of axial stress (force over the cylinder's
// cross-section) over the gauge axial strain, and Poisson's ratio from the slope of lateral
// over gauge axial strain, both fitted between 10 % and 50 % of the peak before the peak; the
// modulus from the platen approach over the length (end effects included) is reported too
// (docs/dem-model.md Sect. 9).
void add_ucs_moduli(nlohmann::json& j, const std::vector<Sample>& samples, std::size_t ipk,
                    const Scene& scene)
{
  const Sample& pk     = samples[ipk];
  double        youngs = 0, poisson = 0, youngs_platen = 0;
  std::vector<double> ea, ep, sa, el;
  const double        area = M_PI * scene.R * scene.R;
  for (std::size_t k = 0; k <= ipk; ++k)
    if (samples[k].force >= 0.1 * pk.force && samples[k].force <= 0.5 * pk.force)
    {
      ea.push_back(samples[k].gauge_strain);
      ep.push_back(samples[k].displacement / scene.L);
      sa.push_back(samples[k].force / area);
      el.push_back(samples[k].lateral_strain);
    }
  if (ea.size() >= 3)
  {
    youngs        = slope(ea, sa);
    poisson       = slope(ea, el);
    youngs_platen = slope(ep, sa);
  }
  j["youngs_modulus_Pa"]        = youngs;
  j["poisson_ratio"]            = poisson;
  j["youngs_modulus_platen_Pa"] = youngs_platen;
  j["peak_stress_Pa"]           = pk.force / (M_PI * scene.R * scene.R);
}

// The energy books at the end (Eqs. 4-8) and their worst imbalance over the run (rows after
// 1 % of the final boundary work).
nlohmann::json energy_summary(const std::vector<Sample>& samples)
{
  const EnergyBooks& fb    = samples.back().books;
  double             worst = 0;
  for (const auto& s : samples)
    if (s.books.work > 0.01 * fb.work)
      worst = std::max(worst, std::fabs(s.books.imbalance()) / s.books.work);
  return {{"E_w_J", fb.work},
          {"E_c_J", fb.contact},
          {"E_b_J", fb.bond},
          {"E_k_J", fb.kinetic},
          {"E_f_J", fb.friction},
          {"E_d_J", fb.damping},
          {"E_broken_J", fb.broken},
          {"E_ejected_J", fb.ejected},
          {"E_s_J", fb.fracture()},
          {"imbalance_over_E_w_final", fb.work > 0 ? std::fabs(fb.imbalance()) / fb.work : 0.0},
          {"imbalance_over_E_w_worst", worst}};
}

// The specimen as packed and the simulation's step (docs/dem-model.md Sects. 3 and 10).
void add_specimen_summary(nlohmann::json& j, const Specimen3D& sp)
{
  j[dem_run::key::critical_time_step] = sp.dt_critical;
  j["safety_factor"]                  = sp.options.safety_factor;
  j["density_scaling"] = {{"quantile", sp.density_scaling.quantile},
                          {"scaled_particles", sp.density_scaling.scaled_particles},
                          {"max_inertia_factor", sp.density_scaling.max_factor},
                          {"added_mass_fraction", sp.density_scaling.added_mass_fraction},
                          {"critical_time_step_unscaled_s", sp.density_scaling.dt_unscaled}};
  j[dem_run::key::packing] = {{"solid_fraction_packed", sp.packing.solid_fraction},
                              {"solid_fraction", sp.solid_fraction},
                              {"porosity", sp.porosity},
                              {"coordination_number", sp.coordination},
                              {"max_overlap_over_rmin", sp.packing.max_overlap},
                              {"relaxation_iterations", sp.packing.iterations},
                              {"removed_in_kerf", sp.removed_kerf},
                              {"removed_for_flats", sp.removed_flats},
                              {"removed_loose", sp.removed_loose},
                              {"unbreakable_bonds", sp.unbreakable_bonds}};
}

// A peak at the first breaks is no fracture peak: the force fell before the crack ran (a
// dynamic overshoot relaxing, measured with platen.elastic_speed_factor = 8 and twice the speed
// at level 1, docs/dem-model.md Sect. 10). Genuine peaks come at 1.6-2 times the force of the
// first break. Platen control (Eq. 18a): the mean speed of each platen over the run is below the
// set speed where the servo slowed it.
void add_platen_summary(nlohmann::json&             j,
                        const Simulation&           sim,
                        const Specimen3D&           sp,
                        const ParameterSet&         p,
                        const std::vector<AeEvent>& events,
                        const Sample&               pk,
                        const std::string&          stop_reason)
{
  const double first_break_force = events.empty() ? 0.0 : events.front().force;
  const bool   peak_at_first_break =
      stop_reason != "max_steps" && !events.empty() && first_break_force > 0.9 * pk.force;
  j["peak_at_first_break"] = peak_at_first_break;
  if (peak_at_first_break)
    log::warning("dem: the peak (" + g(pk.force) + " N) lies at the first bond breaks (" +
                 g(first_break_force) +
                 " N): the force fell before the crack ran, a dynamic overshoot, not a fracture "
                 "peak; lower platen.elastic_speed_factor or the platen speed");
  j["platen"] = {{"servo", p.text("platen.servo")},
                 {"servo_ratio", p.real("platen.servo_ratio")},
                 {"set_speed_m_per_s", sp.platens.step_displacement / sim.dt()},
                 {"step_displacement_m", sp.platens.step_displacement},
                 {"elastic_speed_factor", p.real("platen.elastic_speed_factor")},
                 {"step_at_first_break", events.empty() ? -1L : events.front().step},
                 {"force_at_first_break_N", first_break_force},
                 {"mean_speed_m_per_s",
                  sim.time() > 0 ? 0.5 * sim.platen_displacement() / sim.time() : 0.0},
                 {"mean_speed_to_peak_m_per_s",
                  pk.time > 0 ? 0.5 * pk.displacement / pk.time : 0.0}};
}
} // namespace

// `ccnbd dem run` (docs/dem-model.md): the scene, its packing and simulation, loading to the
// stop, the histories, the summary, then the snapshots by replay.
RunResult run_scene(const std::string& scene_path, const RunOptions& opt)
{
  if (opt.out_dir.empty())
    throw InputError("dem run: --out DIR is required");
  // 1. The scene and its specimen: packing, bonds, platens (Sects. 3-6).
  const auto          t_start = std::chrono::steady_clock::now();
  const Scene         scene   = read_scene(scene_path);
  const ParameterSet& p       = scene.params;
  const std::uint64_t hash    = fnv1a64(p.to_string());
  log::info("dem: packing " + to_string(scene.shape) + " specimen (seed " +
            std::to_string(p.integer("scene.seed")) + ")");
  Specimen3D       sp      = build_specimen(scene, opt.threads);
  const auto       t_built = std::chrono::steady_clock::now();
  log::info("dem: " + std::to_string(sp.particles.size()) + " particles, " +
            std::to_string(sp.bonds.size()) + " bonds, solid fraction " + g(sp.solid_fraction) +
            ", coordination " + g(sp.coordination) + ", dt " + g(sp.options.dt) + " s");
  // The stores move into the simulation (a second copy was a quarter of the paper scene's
  // memory, docs/dem-speed.md); sp keeps the platens, options and packing statistics.
  Simulation sim(std::move(sp.particles), std::move(sp.bonds), sp.contact, sp.options, sp.platens);

  // 2. A resume from a checkpoint, or checkpoint 0.
  std::vector<Sample> samples;
  RunPaths            paths;
  paths.out   = opt.out_dir;
  paths.ckdir = paths.out / dem_run::checkpoints_dir;
  paths.rpdir = paths.ckdir / "replay";
  if (!opt.resume.empty())
  {
    read_checkpoint(opt.resume, hash, sim, samples);
    log::info("dem: resumed at step " + std::to_string(sim.steps()));
  }
  else
    write_checkpoint((paths.ckdir / checkpoint_name(0)).string(), hash, sim, samples);

  // 3. Loading to the stop, and the histories.
  const LoopResult loop = load_until_stop(sim, scene, opt, paths, hash, samples);
  write_histories(paths.out, p, samples, sim.events());

  // 4. The summary: peak, energy closure, AE near the crack plane at the peak.
  const auto&       events = sim.events();
  const std::size_t ipk    = peak_index(samples);
  const Sample&     pk     = samples[ipk];
  const long        run_steps = sim.steps() - loop.first_step;
  nlohmann::json    j;
  j["scene"]                            = scene_path;
  j["shape"]                            = to_string(scene.shape);
  j["specimen"]                         = scene.specimen_name;
  j["seed"]                             = p.integer("scene.seed");
  j["threads"]                          = opt.threads;
  j[dem_run::key::peak_force]           = pk.force;
  j[dem_run::key::displacement_at_peak] = pk.displacement;
  j["step_at_peak"]                     = pk.step;
  j["particles"]                        = sim.particles().size();
  j["bonds"]                            = sim.bonds().size();
  j["broken_bonds"]                     = sim.broken_bonds();
  j["steps"]                            = sim.steps();
  j[dem_run::key::time_step]            = sim.dt();
  j["stop_reason"]                      = loop.stop_reason;
  add_specimen_summary(j, sp);
  if (scene.shape == SceneShape::ucs)
    add_ucs_moduli(j, samples, ipk, scene);
  j["energy"]            = energy_summary(samples);
  j["ae"]                = ae_summary(events, pk, scene, sp.platens);
  j["ejected_particles"] = sim.ejected_particles();
  add_platen_summary(j, sim, sp, p, events, pk, loop.stop_reason);

  // 5. The snapshots by replay (Sect. 9), the timings, summary.json.
  RunResult r;
  r.events = events; // a copy: the replay below reuses sim
  if (p.text("run.snapshots") == "yes")
    j["snapshots"] = write_snapshots(sim, samples, ipk, hash, paths.out, paths.ckdir, paths.rpdir);
  else
    j["snapshots"] = nlohmann::json::array();
  fs::remove_all(paths.rpdir); // replay checkpoints serve the snapshots only (a resume uses checkpoints/)
  j["wall_seconds"] =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  j["build_seconds"] = std::chrono::duration<double>(t_built - t_start).count();
  j["loop_seconds"]  = loop.loop_s;
  j["particle_steps_per_second"] =
      loop.loop_s > 0 ? static_cast<double>(run_steps) * sim.particles().size() / loop.loop_s
                      : 0.0;
  j["loop_cpu_seconds"] = loop.loop_cpu_s; // all threads together
  j["particle_steps_per_cpu_second"] =
      loop.loop_cpu_s > 0
          ? static_cast<double>(run_steps) * sim.particles().size() / loop.loop_cpu_s
          : 0.0;
  write_json_summary((paths.out / dem_run::summary_json).string(), j, opt.command_line);
  r.samples = std::move(samples);
  r.summary = j;
  return r;
}
} // namespace ccnbd::dem
