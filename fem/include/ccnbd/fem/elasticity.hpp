// Linear isotropic small-strain elasticity on a gmsh tetrahedral mesh (mesh contract:
// meshes/include/ccnbd/meshes/mesh_contract.hpp), deal.II 9.4 + Trilinos ML, MPI-ready
// (parallel::shared triangulation on one rank, parallel::fullydistributed on several; one rank
// by default).
//
// Boundary conditions by physical tag: ligament (11) u_y = 0, symmetry_z (12) u_z = 0,
// symmetry_x (13) u_x = 0; crack_face (10), outer (1), kerf_wall (14) traction-free; load_patch
// (2) carries a normal pressure (uniform, or the Hertz profile p0 sqrt(1 - (y/b)^2) scaled to a
// given resultant force). Elements: FE_SimplexP<3>(p)^3 with MappingFE(FE_SimplexP<3>(1)).
// Solver: CG preconditioned by algebraic multigrid that is given the six rigid-body modes as its
// near null space (../shared/notes/fem-methods.md, sections 3.4, 5): Trilinos ML through deal.II
// (SolverOptions::Backend::ml), or PETSc's KSPCG with PCGAMG, block size 3, driven by PETSc's
// options database (Backend::gamg; elasticity_petsc.cpp). docs/fem-ystar.md "Solver backends"
// measures both.
// The deal.II objects live behind a pointer (model_impl.hpp) so this header stays light.
#pragma once

#include <array>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace dealii
{
template <int dim, int spacedim> class DoFHandler;
template <int dim, int spacedim> class Mapping;
template <int dim, int spacedim> class DataOut;
template <typename Number> class Vector;
} // namespace dealii

namespace ccnbd::fem
{
/// The one VTU writer of a displacement field (ElasticModel::write_vtu on one rank,
/// CohesiveModel::write_vtu): `u` on `dof` as the vector "displacement_m", any extra data added
/// by `extra` (e.g. cell data), patches of the element degree, written atomically.
void write_displacement_vtu(const dealii::DoFHandler<3, 3>& dof, const dealii::Mapping<3, 3>& mapping,
                            unsigned int degree, const dealii::Vector<double>& u,
                            const std::string& path,
                            const std::function<void(dealii::DataOut<3, 3>&)>& extra = {});

/// Makes sure MPI is initialised (MPI_Init on first use, MPI_Finalize at exit).
void ensure_mpi();
int  mpi_rank();
/// Every rank's string, in rank order, on every rank (collective on MPI_COMM_WORLD).
std::vector<std::string> mpi_allgather(const std::string& mine);
int  mpi_size();

/// Rank-local FEM, for the members of an ensemble (a report stage, a table geometry): while a
/// RankLocalScope is alive, this process's FEM models are built on MPI_COMM_SELF and the FEM
/// functions neither share work with the other ranks nor wait for them, exactly as on one rank
/// (as PETSc's PETSC_COMM_WORLD may be set to a sub-communicator). Scopes nest.
class RankLocalScope
{
public:
  RankLocalScope();
  ~RankLocalScope();
  RankLocalScope(const RankLocalScope&)            = delete;
  RankLocalScope& operator=(const RankLocalScope&) = delete;
};
/// True inside a RankLocalScope.
bool rank_local();
/// The rank and the number of ranks that share each FEM model: 0 and 1 inside a RankLocalScope,
/// else those of MPI_COMM_WORLD.
int  model_rank();
int  model_size();
/// Waits for the ranks that share the FEM models (nothing inside a RankLocalScope).
void model_barrier();

struct Material
{
  double E  = 1e9;  ///< Young's modulus [Pa]
  double nu = 0.25; ///< Poisson's ratio
  /// E' = E/(1 - nu^2): the plane-strain convention used along the whole 3D front.
  double plane_strain_modulus() const { return E / (1.0 - nu * nu); }
};

struct Load
{
  enum class Profile
  {
    uniform, ///< normal pressure `pressure` on load_patch (negative = tension)
    hertz    ///< p(y) = p0 sqrt(1 - (y/b)^2), p0 chosen so that the x-resultant is `force`
  };
  Profile profile    = Profile::uniform;
  double  pressure   = 0; ///< [Pa]
  double  force      = 0; ///< [N]: sum over the model's load patches of |F_x|
  double  half_width = 0; ///< b [m] of the Hertz strip (y measured from the load line y = 0)
};

struct SolverOptions
{
  enum class Backend
  {
    ml,  ///< deal.II SolverCG + TrilinosWrappers::PreconditionAMG (ML)
    gamg ///< PETSc KSPCG + PCGAMG on a PETScWrappers matrix (options database honoured)
  };
  Backend backend        = Backend::ml;
  double  rel_tol        = 1e-10; ///< CG stop: ||r|| <= rel_tol ||b|| (unpreconditioned norm)
  int     max_iterations = 4000;
  /// PETSc options database entries for the gamg backend ("-pc_gamg_threshold 0.02
  /// -ksp_monitor"), inserted after PETSC_OPTIONS and so taking precedence over it.
  std::string petsc_options;
  // Trilinos ML (smoothed aggregation) settings; docs/fem-ystar.md "Speed" measures them.
  int    amg_sweeps    = 2;    ///< Chebyshev smoother sweeps per level
  double amg_threshold = 0.02; ///< aggregation drop threshold
  /// Aggregate the three displacement DoFs of a node together ("PDE equations" = 3; used only
  /// when the numbering is node-interleaved, which solve() checks): far fewer coarse DoFs.
  bool   amg_nodal       = true;
  double amg_damping     = 4.0 / 3.0; ///< prolongator smoothing factor (0: plain aggregation)
  int    amg_coarse_size = 2000;      ///< direct solve below this size
};

/// Sizes, iteration counts and the time split of one solve [s].
struct SolveStats
{
  std::size_t n_cells = 0, n_dofs = 0;
  int         iterations = 0, n_ranks = 1;
  bool        amg_nodal  = false; ///< AMG aggregated by node (3 DoFs) rather than by DoF
  std::string solver     = "ml"; ///< the backend that solved: "ml" or "gamg"
  std::size_t peak_rss_kB = 0;   ///< this process's peak resident set after the solve [kB]
  bool        converged = false;
  double      residual  = 0;
  double      t_read = 0, t_setup = 0, t_assemble = 0, t_precondition = 0, t_solve = 0;
};

/// A pin: component `component` fixed to 0 at the support point nearest `point` (removes a
/// rigid-body mode that the symmetry conditions leave free; the load must be balanced).
struct PointConstraint
{
  std::array<double, 3> point{};
  int                   component = 0;
};

class ElasticModel
{
public:
  /// Reads `msh_path` (MSH 4.1 ASCII, stream reader), refines it `n_refinements` times.
  ElasticModel(const std::string& msh_path, int degree = 2, int n_refinements = 0);
  /// As above; `rank_local` = true builds the model on this MPI rank alone (MPI_COMM_SELF), so
  /// that the ranks of a run can solve different problems at the same time (also inside a
  /// RankLocalScope, whatever `rank_local`).
  ElasticModel(const std::string& msh_path, int degree, int n_refinements, bool rank_local);
  ~ElasticModel();
  ElasticModel(const ElasticModel&)            = delete;
  ElasticModel& operator=(const ElasticModel&) = delete;

  void add_point_constraint(const PointConstraint& c);

  /// Assembles and solves. Throws std::runtime_error if a tag the model needs is missing.
  const SolveStats& solve(const Material& m, const Load& load, const SolverOptions& opt = {});

  /// Strain energy of the model U = f.u/2 [J] (work-conjugate: C = 2U/P^2 at fixed load shape).
  double strain_energy() const;
  /// Sum of |F_x| (Hertz) or |F_y| (uniform) of the applied patch tractions [N].
  double            applied_force() const { return applied_force_; }
  const SolveStats& stats() const { return stats_; }
  /// Writes the displacement (and material id) as VTU (rank 0 writes; atomic rename).
  void write_vtu(const std::string& path) const;

  struct Impl;
  Impl&       impl() { return *impl_; }
  const Impl& impl() const { return *impl_; }

private:
  std::unique_ptr<Impl> impl_;
  SolveStats            stats_;
  double                applied_force_ = 0;
};
} // namespace ccnbd::fem
