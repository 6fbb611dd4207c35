// Ensembles over MPI ranks with one atomic result file per member (ensemble.hpp).
#include "ccnbd/pipeline/ensemble.hpp"

#include "ccnbd/core/error.hpp"
#include "ccnbd/core/log.hpp"
#include "ccnbd/core/output.hpp"
#include "ccnbd/fem/elasticity.hpp"

#include <mpi.h>
#include <sys/resource.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace ccnbd::pipeline
{
namespace
{
std::string member_path(const std::string& folder, const std::string& id, const char* ext)
{
  return (std::filesystem::path(folder) / (id + ext)).string();
}

} // namespace

double process_cpu_seconds()
{
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

std::optional<nlohmann::json> read_member(const std::string& folder, const EnsembleMember& m)
{
  const std::string path = member_path(folder, m.id, ".json");
  std::ifstream     in(path);
  if (!in)
    return std::nullopt;
  std::stringstream ss;
  ss << in.rdbuf();
  nlohmann::json j;
  try
  {
    j = nlohmann::json::parse(ss.str());
  }
  catch (const std::exception& e)
  {
    throw InputError("ensemble member file " + path + " is not valid JSON (" + e.what() +
                     "); delete it to recompute the member");
  }
  if (!j.is_object() || !j.contains("key") || !j.contains("result") || !j["key"].is_string())
    throw InputError("ensemble member file " + path +
                     " lacks the members \"key\" (text) and \"result\"; delete it to recompute");
  if (j["key"].get<std::string>() != m.key)
    return std::nullopt; // another input: recomputed and overwritten
  return j["result"];
}

nlohmann::json read_member_cost(const std::string& folder, const EnsembleMember& m)
{
  std::ifstream in(member_path(folder, m.id, ".cost.json"));
  if (!in)
    return nlohmann::json::object();
  std::stringstream ss;
  ss << in.rdbuf();
  return nlohmann::json::parse(ss.str(), nullptr, false);
}

EnsembleReport run_ensemble(const std::vector<EnsembleMember>&                members,
                            const std::function<nlohmann::json(std::size_t)>& compute,
                            const EnsembleOptions&                            opt)
{
  fem::ensure_mpi();
  const auto t0   = std::chrono::steady_clock::now();
  const int  rank = fem::mpi_rank(), size = fem::mpi_size();
  std::filesystem::create_directories(opt.folder);
  EnsembleReport rep;
  rep.n_members = members.size();
  // which members are finished: rank 0 looks, everyone gets the same list
  std::string done(members.size(), '0');
  if (rank == 0)
    for (std::size_t i = 0; i < members.size(); ++i)
      done[i] = read_member(opt.folder, members[i]) ? '1' : '0';
  MPI_Bcast(done.data(), int(done.size()), MPI_CHAR, 0, MPI_COMM_WORLD);
  std::vector<std::size_t> pending;
  for (std::size_t i = 0; i < members.size(); ++i)
    if (done[i] == '1')
      ++rep.n_finished_before;
    else
      pending.push_back(i);
  if (opt.max_new >= 0 && pending.size() > std::size_t(opt.max_new))
    pending.resize(std::size_t(opt.max_new));
  rep.n_pending = pending.size();
  // round-robin over the pending list: rank r takes pending[r], pending[r + size], ...
  const std::size_t mine_n = pending.size() > std::size_t(rank)
                               ? (pending.size() - std::size_t(rank) + size - 1) / std::size_t(size)
                               : 0;
  log::Progress progress(opt.label + (size > 1 ? " (rank 0 of " + std::to_string(size) + ")" : ""),
                         long(mine_n));
  std::string failed_here;
  long        computed_here = 0, k = 0;
  for (std::size_t p = std::size_t(rank); p < pending.size(); p += std::size_t(size))
  {
    const auto& m = members[pending[p]];
    try
    {
      nlohmann::json r = compute(pending[p]);
      if (r.is_object() && r.contains("cost") && r.contains("result"))
      { // the cost (times, rank) apart: the result files are the same for any rank count
        nlohmann::json c = r["cost"];
        c["mpi_rank"]    = rank;
        c["mpi_ranks"]   = size;
        write_file_atomic(member_path(opt.folder, m.id, ".cost.json"), c.dump(1) + "\n");
        r = r["result"];
      }
      nlohmann::json j = {{"key", m.key}, {"result", r}};
      write_file_atomic(member_path(opt.folder, m.id, ".json"), j.dump(1) + "\n");
      std::filesystem::remove(member_path(opt.folder, m.id, ".error.txt"));
      ++computed_here;
    }
    catch (const std::exception& e)
    {
      write_file_atomic(member_path(opt.folder, m.id, ".error.txt"), std::string(e.what()) + "\n");
      failed_here += m.id + ": " + e.what() + "\n";
      log::warning(opt.label + ": member " + m.id + " failed: " + e.what());
    }
    progress.update(++k);
  }
  progress.finish();
  long total = 0;
  MPI_Allreduce(&computed_here, &total, 1, MPI_LONG, MPI_SUM, MPI_COMM_WORLD);
  rep.n_computed = std::size_t(total);
  for (const auto& s : fem::mpi_allgather(failed_here))
  {
    std::stringstream ss(s);
    for (std::string line; std::getline(ss, line);)
      if (!line.empty())
        rep.failed.push_back(line);
  }
  rep.complete = rep.n_finished_before + rep.n_computed == rep.n_members;
  rep.wall_s   = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return rep;
}
} // namespace ccnbd::pipeline
