// An ensemble of independent members (the geometries of a Y* table, the seeds and levels of a DEM
// study) shared out over the MPI ranks of MPI_COMM_WORLD, with one result file per member so that
// a killed run resumes without recomputing a finished member.
//
// Contract:
//   - every member has an id (its file name) and a key (a text naming all of its inputs);
//   - FOLDER/<id>.json holds {"key": key, "result": ...}, written atomically (temporary + rename)
//     by the rank that computed it; a member whose file exists with the same key is finished;
//   - the pending members (in member order) are dealt round-robin to the ranks, so the same
//     members run whatever the rank count, each the same computation: the files are identical
//     for any N (members must not depend on the rank or on MPI_COMM_WORLD);
//   - a result of the form {"result": R, "cost": C} is split: R goes to <id>.json, C (times)
//     with the rank to <id>.cost.json, so that the result files are byte-identical for any N;
//   - a member that throws leaves FOLDER/<id>.error.txt and no result; it is retried next time.
// MPI is the engine (mpirun, srun); no other distributed layer.
#pragma once

#include <nlohmann/json.hpp>

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace ccnbd::pipeline
{
struct EnsembleMember
{
  std::string id;  ///< file name stem (no '/')
  std::string key; ///< the member's inputs as text: a file with another key is recomputed
};

struct EnsembleOptions
{
  std::string folder;         ///< where the member files go
  long        max_new = -1;   ///< compute at most this many pending members in all (-1: all)
  std::string label = "ensemble"; ///< progress label
};

struct EnsembleReport
{
  std::size_t              n_members = 0, n_finished_before = 0, n_computed = 0, n_pending = 0;
  std::vector<std::string> failed; ///< "id: message", over all ranks
  bool                     complete = false; ///< every member has its result file
  double                   wall_s   = 0;
};

/// The finished result of a member, if its file exists with this key (else nullopt). Throws
/// InputError when the file exists but is not valid JSON of the contract (it names the file).
std::optional<nlohmann::json> read_member(const std::string& folder, const EnsembleMember& m);

/// The member's cost file (<id>.cost.json), or an empty object when there is none.
nlohmann::json read_member_cost(const std::string& folder, const EnsembleMember& m);

/// Runs the pending members over the ranks (collective on MPI_COMM_WORLD: every rank calls it
/// with the same members). `compute(i)` returns member i's result. Returns, on every rank, the
/// same report.
EnsembleReport run_ensemble(const std::vector<EnsembleMember>&              members,
                            const std::function<nlohmann::json(std::size_t)>& compute,
                            const EnsembleOptions&                            opt);

/// One member's outcome in share_out: its result, or the message of what it threw.
struct MemberOutcome
{
  nlohmann::json result;
  std::string    error;               ///< empty: finished
  bool           input_error = false; ///< it threw an InputError (bad input, exit status 2)
  bool           failed() const { return !error.empty(); }
};

/// Members 0..n-1 dealt round-robin to the ranks of MPI_COMM_WORLD (rank r computes r, r + N,
/// r + 2N, ...), each by `compute(i)` inside a fem::RankLocalScope: its FEM on this rank alone,
/// its DEM on this rank's threads. Collective (every rank calls it with the same n); returns every
/// member's outcome, in member order, on every rank. The results travel as JSON: keep them small.
/// One rank: the plain loop.
std::vector<MemberOutcome> share_out(std::size_t                                        n,
                                     const std::function<nlohmann::json(std::size_t)>& compute,
                                     const std::string&                                 label);

/// share_out's results alone; the first failed member is thrown on every rank ("LABEL: member
/// i: message", an InputError if it threw one).
std::vector<nlohmann::json> map_over_ranks(std::size_t                                        n,
                                           const std::function<nlohmann::json(std::size_t)>& compute,
                                           const std::string&                                 label);

/// Runs `f` on rank 0, then (once it has finished: a cache it fills is there) on the other ranks.
/// Collective. An exception on rank 0 is thrown on every rank, the other ranks not running `f`.
void root_first(const std::function<void()>& f);

/// CPU seconds of this process (user + system) since it started.
double process_cpu_seconds();
} // namespace ccnbd::pipeline
