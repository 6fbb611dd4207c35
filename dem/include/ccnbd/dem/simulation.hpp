// The explicit DEM time loop: neighbour list, bond law, breaks, contact law, platens, force
// gathering in a fixed order, central-difference integration with local damping, energy books
// and run-time checks (docs/dem-model.md). Results do not depend on the number of threads.
#pragma once

#include "ccnbd/dem/laws.hpp"
#include "ccnbd/dem/neighbors.hpp"
#include "ccnbd/dem/state.hpp"

#include <cstddef>
#include <iosfwd>
#include <new>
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
  /// true: the simple paths of the time loop (tests): the bond law runs bond by bond (scalar),
  /// the contact lists are rebuilt whenever a bond breaks, the force gather reads the output
  /// slot of every candidate contact, touching or not, and every particle is tested against the
  /// platens. false: the bond law runs on several bonds at once (SIMD lanes), a broken pair
  /// joins the lists in place, the gather reads only the touching contacts (the others hold
  /// zeros), and only the particles near a platen are tested. The same bits either way.
  bool   reference_paths = false;
  double safety_factor = 0;    ///< only reported in messages
};

/// Two rigid platens normal to x, moving towards each other (docs/dem-model.md Sect. 6).
struct Platens
{
  bool             enabled = false;
  double           x_left = 0, x_right = 0; ///< current positions [m]
  double           step_displacement = 0;   ///< travel of each platen per step [m]
  /// The set speed is step_displacement times this factor until the first bond breaks (the
  /// elastic part, docs/dem-model.md Sect. 6, Eq. 18b); 1: the same speed throughout.
  double           elastic_speed_factor = 1;
  long             ramp_steps        = 0;   ///< linear speed ramp at the start
  /// Curved jaws (loading arcs, docs/dem-model.md Sect. 6): > 0, each platen is the cylinder of
  /// this radius about z that touches the plane x = x_left (x_right) at y = 0, concave towards
  /// the specimen; 0: flat platens.
  double           jaw_radius = 0; ///< [m]
  PlatenContactLaw law;
  /// Quasi-static servo (docs/dem-model.md Sect. 6, Eq. 18a): from the first broken bond on,
  /// while E_k > servo_ratio (E_c + E_b) the platens move at the speed factor
  /// max(servo_min_factor, servo_ratio (E_c + E_b) / E_k) of their set speed.
  bool   servo            = false;
  double servo_ratio      = 0; ///< kinetic over strain energy the servo holds to [-]
  double servo_min_factor = 0; ///< smallest speed factor while the servo acts [-]
};

/// Speed factor of the servo (Eq. 18a) for kinetic energy e_k and strain energy e_p [J].
double servo_speed_factor(const Platens& platens, double e_k, double e_p);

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
  double ejected  = 0; ///< E_ejected, kinetic energy of loose fragments removed (Sect. 8)
  double internal() const
  {
    return contact + bond + kinetic + friction + damping + broken + ejected;
  }
  double imbalance() const { return work + initial - internal(); }
  /// Eq. 8; the kinetic energy of removed fragments counts as E_k (it is not fracture energy).
  double fracture() const { return work - (contact + bond + kinetic + ejected + friction); }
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

namespace detail
{
/// Allocator of arrays that start on a 64-byte cache line (the bond loop's streaming stores
/// write whole lines, Simulation::compute_bonds_in_lanes()).
template <class T> struct LineAligned
{
  using value_type = T;
  LineAligned()    = default;
  template <class U> LineAligned(const LineAligned<U>&) {}
  T* allocate(std::size_t n)
  {
    return static_cast<T*>(::operator new (n * sizeof(T), std::align_val_t{64}));
  }
  void deallocate(T* p, std::size_t) { ::operator delete (p, std::align_val_t{64}); }
  template <class U> bool operator==(const LineAligned<U>&) const { return true; }
  template <class U> bool operator!=(const LineAligned<U>&) const { return false; }
};
} // namespace detail

class Simulation
{
public:
  Simulation(ParticleStore     particles,
             BondStore         bonds,
             LinearContactLaw  contact,
             SimulationOptions options,
             Platens           platens = {});

  /// Critical time step estimate sqrt(min(m/K_t, I/K_r)) (docs/dem-model.md Eq. 21): the
  /// smallest of particle_time_steps().
  static double critical_time_step(const ParticleStore&    p,
                                   const BondStore&        b,
                                   const LinearContactLaw& contact,
                                   const PlatenContactLaw* platen);
  /// Each particle's own limit min(sqrt(m_i/K_t,i), sqrt(I_i/K_r,i)) of Eq. 21 [s].
  static std::vector<double> particle_time_steps(const ParticleStore&    p,
                                                 const BondStore&        b,
                                                 const LinearContactLaw& contact,
                                                 const PlatenContactLaw* platen);

  void step();
  void run(long n_steps);

  long                 steps() const { return step_; }
  double               time() const { return time_; }
  double               dt() const { return opt_.dt; }
  const EnergyBooks&   books() const { return books_; }
  const ParticleStore& particles() const { return p_; }
  /// Mutable access (tests, set-up): the next step() lists the platens' candidates anew.
  ParticleStore& particles()
  {
    platen_list_stale_ = true;
    return p_;
  }
  const BondStore&            bonds() const { return b_; }
  const ContactStore&         contacts() const { return c_; }
  const Platens&              platens() const { return platens_; }
  const std::vector<AeEvent>& events() const { return events_; }
  long                        broken_bonds() const { return n_broken_; }
  /// Particles removed so far as loose fragments: clusters of at most 1 % of the particles
  /// (bonded among themselves only) that left the escape box after the first break
  /// (docs/dem-model.md Sect. 8); their kinetic energy is books().ejected.
  long ejected_particles() const { return n_ejected_; }
  /// 1 for a removed particle (it stays in the arrays, frozen where it left, out of every list).
  const std::vector<std::uint8_t>& removed() const { return removed_; }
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
  /// The checkpoint's fields in file order, written once for save() and load()
  /// (simulation_state.cpp): `Self` is the (const) Simulation, `Archive` a writer or a reader.
  template <class Self, class Archive> static void visit_state(Self& s, Archive& ar);
  void rebuild_contacts();
  void build_contact_adjacency();
  void build_bond_adjacency();
  void activate_contact(std::int32_t k);
  PairKinematics pair_kinematics(std::int32_t i, std::int32_t j) const;
  // The phases of a step. Those marked (for) hold an orphaned `omp for` and run inside the one
  // parallel region of step(); the others run on one thread.
  void compute_bonds();          // (for) bond law, breaking bonds listed per thread
  void handle_breaks();          // breaks in bond order, AE events
  void compute_contacts();       // (for, nowait)
  void compute_platens();        // (for) the platens' candidates (all: reference paths)
  void list_platen_candidates(); // the particles near a platen
  struct PlatenOverlap
  {
    double overlap; ///< [m], negative: the gap
    Vec3   normal;  ///< from the platen to the particle
  };
  PlatenOverlap platen_overlap(int side, std::size_t i) const;
  void gather_and_integrate();   // (for) force sum in fixed order, then central difference
  void partial_sums();           // (for) block sums of the energy terms
  void handle_escapes();         // escape check, loose-fragment removal
  void update_books_and_check();

  ParticleStore        p_;
  BondStore            b_;
  ContactStore         c_;
  LinearContactLaw     contact_;
  SimulationOptions    opt_;
  Platens              platens_;
  EnergyBooks          books_;
  double               internal0_ = 0;
  long                 step_ = 0, n_broken_ = 0, n_ejected_ = 0;
  double               time_ = 0, travel_ = 0, x_left_prev_ = 0, x_right_prev_ = 0;
  double               force_left_ = 0, force_right_ = 0;
  Vec3                 box_lo_, box_hi_;
  std::vector<Vec3>    pos_at_build_;
  std::vector<AeEvent> events_;

  // Per-interaction results of the current step (written in parallel, one slot each): force
  // on j and the moments on i and j side by side, so that the gather reads one cache line.
  struct PairOut
  {
    Vec3 f;    ///< force on j
    Vec3 m[2]; ///< moments on i and on j (indexed by the side bit of an adjacency entry)
  };
  std::vector<PairOut, detail::LineAligned<PairOut>> bout_;
  std::vector<double, detail::LineAligned<double>>   be_;
  std::vector<PairOut>                               cout_;
  std::vector<double>                                ce_, cslip_;
  BondConstantArrays         bc_;   ///< per bond, from b_ (derived, not checkpointed)
  std::vector<std::int32_t>  cact_; ///< contacts whose pair has no intact bond, ascending
  std::vector<std::int32_t>  bond_pair_;  ///< per bond: its pair in c_ while intact, -1 if none
  double                     moved2_ = 0; ///< largest squared move since the list was built
  double                     e_bond_ = 0; ///< energy scale of the run-time check [J]
  // Per-particle results.
  std::vector<Vec3>         pf_, pm_, wall_fs_left_, wall_fs_right_;
  std::vector<double>       pe_, pslip_, pfl_, pfr_, ek_, ed_, ew_;
  std::vector<std::int32_t> platen_list_; ///< particles that can touch a platen (derived)
  double                    platen_list_xl_ = 0, platen_list_xr_ = 0; ///< platens then [m]
  bool                      platen_list_stale_ = true;
  // CSR adjacency: interactions of each particle, in fixed order; entry = 2 * index + side.
  std::vector<std::int64_t> badj_start_, cadj_start_;
  std::vector<std::int32_t> badj_, cadj_;
  std::vector<std::int32_t> cadj_count_;   ///< active entries of each particle's cadj_ segment
  std::vector<std::int32_t> nbond_intact_; ///< intact bonds per particle (derived)
  std::vector<std::uint8_t> removed_;      ///< removed loose fragments (checkpointed)
  // Per-thread results of the parallel phases (thread t writes slot t only).
  struct Break
  {
    std::int32_t bond;
    int          mode;
  };
  struct ThreadScratch
  {
    std::vector<Break>        breaks;  ///< bonds that break this step, ascending
    std::vector<std::int32_t> escaped; ///< particles outside the escape box, ascending
    double                    moved2 = 0;
    char                      pad[64];
  };
  std::vector<ThreadScratch> ts_;
  void compute_bonds_one_by_one(std::vector<Break>& breaks); // the two paths of compute_bonds()
  void compute_bonds_in_lanes(std::vector<Break>& breaks);
  void store_bond(
      long k, const BondForces& s, const PairForce& f, std::vector<Break>& breaks, bool streamed);
  void stream_output(long k, const PairForce& f);
  std::vector<double>        partial_; ///< block sums of the energy terms (partial_sums())
  long                       nblk_b_ = 0, nblk_c_ = 0, nblk_p_ = 0;
  bool                       removed_this_step_ = false;
};
} // namespace ccnbd::dem
