// The explicit DEM time loop: neighbour list, bond law, breaks, contact law, platens, force
// gathering in a fixed order, central-difference integration with local damping, energy books
// and run-time checks (docs/dem-model.md). Results do not depend on the number of threads.
#pragma once

#include "ccnbd/dem/laws.hpp"
#include "ccnbd/dem/neighbors.hpp"
#include "ccnbd/dem/state.hpp"

#include <iosfwd>
#include <stdexcept>
#include <string>
#include <vector>

namespace ccnbd::dem
{
/// A run that cannot go on (unstable time step, energy from nowhere, particles escaping).
class SimulationError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

struct SimulationOptions
{
  double dt            = 0; ///< time step [s]
  double damping       = 0; ///< local non-viscous damping coefficient alpha [-]
  double skin          = 0; ///< Verlet-list skin [m]
  int    threads       = 1;
  bool   cell_list     = true; ///< false: brute-force neighbour search (tests)
  double safety_factor = 0;    ///< only reported in messages
};

/// Two rigid platens normal to x, moving towards each other (docs/dem-model.md Sect. 6).
struct Platens
{
  bool             enabled = false;
  double           x_left = 0, x_right = 0; ///< current positions [m]
  double           step_displacement = 0;   ///< travel of each platen per step [m]
  long             ramp_steps        = 0;   ///< linear speed ramp at the start
  PlatenContactLaw law;
};

/// Energy books, docs/dem-model.md Sect. 8 (paper Eqs. 4-8). All in J.
struct EnergyBooks
{
  double work     = 0; ///< E_w, boundary work (Eq. 4)
  double contact  = 0; ///< E_c (Eq. 5-1), platen contacts included
  double bond     = 0; ///< E_b (Eq. 5-2)
  double kinetic  = 0; ///< E_k (Eq. 7)
  double friction = 0; ///< E_f (Eq. 6)
  double damping  = 0; ///< E_d, work of the local damping forces
  double broken   = 0; ///< E_broken, strain energy removed with broken bonds
  double initial  = 0; ///< energy present at the start (initial velocities)
  double internal() const { return contact + bond + kinetic + friction + damping + broken; }
  double imbalance() const { return work + initial - internal(); }
  double fracture() const { return work - (contact + bond + kinetic + friction); } ///< Eq. 8
};

struct AeEvent
{
  long         step = 0;
  double       time = 0, displacement = 0, force = 0;
  Vec3         position;
  int          mode   = 0; ///< 1 tensile, 2 shear
  double       energy = 0; ///< bond strain energy released [J]
  std::int64_t id_i = 0, id_j = 0;
};

class Simulation
{
public:
  Simulation(ParticleStore     particles,
             BondStore         bonds,
             LinearContactLaw  contact,
             SimulationOptions options,
             Platens           platens = {});

  /// Critical time step estimate sqrt(min(m/K_t, I/K_r)) (docs/dem-model.md Eq. 21).
  static double critical_time_step(const ParticleStore&    p,
                                   const BondStore&        b,
                                   const LinearContactLaw& contact,
                                   const PlatenContactLaw* platen);

  void step();
  void run(long n_steps);

  long                        steps() const { return step_; }
  double                      time() const { return time_; }
  double                      dt() const { return opt_.dt; }
  const EnergyBooks&          books() const { return books_; }
  const ParticleStore&        particles() const { return p_; }
  ParticleStore&              particles() { return p_; }
  const BondStore&            bonds() const { return b_; }
  const ContactStore&         contacts() const { return c_; }
  const Platens&              platens() const { return platens_; }
  const std::vector<AeEvent>& events() const { return events_; }
  long                        broken_bonds() const { return n_broken_; }
  /// Force of the platens on the specimen (mean of both, compressive positive) [N].
  double platen_force() const { return 0.5 * (force_left_ + force_right_); }
  double platen_force_left() const { return force_left_; }
  double platen_force_right() const { return force_right_; }
  /// Approach of the two platens since the start [m].
  double platen_displacement() const { return travel_; }
  /// Fraction of each particle's bonds that are broken (VTU "damage").
  std::vector<double> damage() const;
  void                set_threads(int t) { opt_.threads = t; }

  void save(std::ostream& os) const;
  void load(std::istream& is);

private:
  void rebuild_contacts();
  void build_contact_adjacency();
  void build_bond_adjacency();
  void compute_bonds();
  void handle_breaks();
  void compute_contacts();
  void compute_platens();
  void gather_forces();
  void integrate();
  void update_books_and_check();

  ParticleStore        p_;
  BondStore            b_;
  ContactStore         c_;
  LinearContactLaw     contact_;
  SimulationOptions    opt_;
  Platens              platens_;
  EnergyBooks          books_;
  double               internal0_ = 0;
  long                 step_ = 0, n_broken_ = 0;
  double               time_ = 0, travel_ = 0, x_left_prev_ = 0, x_right_prev_ = 0;
  double               force_left_ = 0, force_right_ = 0;
  Vec3                 box_lo_, box_hi_;
  std::vector<Vec3>    pos_at_build_;
  std::vector<AeEvent> events_;

  // Per-interaction results of the current step (written in parallel, one slot each): force
  // on j and the moments on i and j side by side, so that the gather reads one cache line.
  struct PairOut
  {
    Vec3 f, mi, mj;
  };
  std::vector<PairOut>       bout_, cout_;
  std::vector<double>        be_, bbreak_, ce_, cslip_;
  std::vector<int>           bmode_;
  std::vector<BondConstants> bc_;   ///< per bond, from b_ (derived, not checkpointed)
  std::vector<std::int32_t>  cact_; ///< contacts whose pair has no intact bond, ascending
  double                     moved2_ = 0; ///< largest squared move since the list was built
  double                     e_bond_ = 0; ///< energy scale of the run-time check [J]
  // Per-particle results.
  std::vector<Vec3>   pf_, pm_, wall_fs_left_, wall_fs_right_;
  std::vector<double> pe_, pslip_, pfl_, pfr_, ek_, ed_, ew_;
  // CSR adjacency: interactions of each particle, in fixed order; entry = 2 * index + side.
  std::vector<std::int64_t> badj_start_, cadj_start_;
  std::vector<std::int64_t> badj_, cadj_;
};
} // namespace ccnbd::dem
