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

std::vector<MemberOutcome> share_out(std::size_t                                        n,
                                     const std::function<nlohmann::json(std::size_t)>& compute,
                                     const std::string&                                 label)
{
  fem::ensure_mpi();
  const int         rank = fem::mpi_rank(), size = fem::mpi_size();
  const std::size_t mine_n =
      n > std::size_t(rank) ? (n - std::size_t(rank) + size - 1) / std::size_t(size) : 0;
  log::Progress progress(label + (size > 1 ? " (rank " + std::to_string(rank) + " of " +
                                                 std::to_string(size) + ")"
                                           : ""),
                         long(mine_n));
  nlohmann::json mine = nlohmann::json::array(); // [i, outcome] of this rank's members
  long           k    = 0;
  for (std::size_t i = std::size_t(rank); i < n; i += std::size_t(size))
  {
    nlohmann::json o = {{"i", i}};
    if (size > 1)
      log::info(label + ": member " + std::to_string(i) + " of " + std::to_string(n) +
                " on rank " + std::to_string(rank) + " of " + std::to_string(size));
    try
    {
      fem::RankLocalScope local;
      o["result"] = compute(i);
    }
    catch (const InputError& e)
    {
      o["error"] = e.what(), o["input_error"] = true;
    }
    catch (const std::exception& e)
    {
      o["error"] = e.what(), o["input_error"] = false;
    }
    if (o.contains("error"))
      log::warning(label + ": member " + std::to_string(i) + " failed: " +
                   o["error"].get<std::string>());
    mine.push_back(std::move(o));
    progress.update(++k);
  }
  progress.finish();
  std::vector<MemberOutcome> all(n);
  for (const auto& part : size > 1 ? fem::mpi_allgather(mine.dump())
                                   : std::vector<std::string>{mine.dump()})
    for (const auto& o : nlohmann::json::parse(part))
    {
      auto& m = all.at(o.at("i").get<std::size_t>());
      if (o.contains("error"))
        m.error = o["error"].get<std::string>(), m.input_error = o["input_error"].get<bool>();
      else
        m.result = o.at("result");
    }
  return all;
}

std::vector<nlohmann::json> map_over_ranks(std::size_t                                        n,
                                           const std::function<nlohmann::json(std::size_t)>& compute,
                                           const std::string&                                 label)
{
  std::vector<nlohmann::json> results;
  const auto                  outcomes = share_out(n, compute, label);
  for (std::size_t i = 0; i < n; ++i)
  {
    const auto& o = outcomes[i];
    if (!o.failed())
    {
      results.push_back(o.result);
      continue;
    }
    const std::string what = label + ": member " + std::to_string(i) + ": " + o.error;
    if (o.input_error)
      throw InputError(what);
    throw std::runtime_error(what);
  }
  return results;
}

void root_first(const std::function<void()>& f)
{
  fem::ensure_mpi();
  if (fem::mpi_size() == 1)
    return f();
  // rank 0's outcome: "" = done, "I..." = InputError, "E..." = another error
  std::string outcome;
  if (fem::mpi_rank() == 0)
  {
    try
    {
      f();
    }
    catch (const InputError& e)
    {
      outcome = std::string("I") + e.what();
    }
    catch (const std::exception& e)
    {
      outcome = std::string("E") + e.what();
    }
  }
  outcome = fem::mpi_allgather(outcome).front();
  if (!outcome.empty())
  {
    if (outcome[0] == 'I')
      throw InputError(outcome.substr(1));
    throw std::runtime_error(outcome.substr(1));
  }
  if (fem::mpi_rank() != 0)
    f();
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
  // the pending members round-robin over the ranks; each writes its own files
  const auto outcomes = share_out(
      pending.size(),
      [&](std::size_t p) -> nlohmann::json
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
        }
        catch (const std::exception& e)
        {
          write_file_atomic(member_path(opt.folder, m.id, ".error.txt"),
                            std::string(e.what()) + "\n");
          throw;
        }
        return nullptr;
      },
      opt.label);
  for (std::size_t p = 0; p < pending.size(); ++p)
    if (outcomes[p].failed())
      rep.failed.push_back(members[pending[p]].id + ": " + outcomes[p].error);
    else
      ++rep.n_computed;
  rep.complete = rep.n_finished_before + rep.n_computed == rep.n_members;
  rep.wall_s   = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return rep;
}
} // namespace ccnbd::pipeline
