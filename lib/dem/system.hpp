#pragma once
// The engine's one public object: spheres between six walls, stepped with
// central differences. One step is
//   refresh candidates (when the skin is used up) -> renumber (every 1000
//   steps, when the order has decayed: "Renumbering" below) -> pair forces, each
//   summed into both its particles in pair order (every particle's partners
//   ascending) -> wall forces -> local damping and integration -> servo ->
//   walls move,
// and gives the same bits for any thread count. Protocols drive it; it
// knows nothing of files.
#include <cstdint>
#include <vector>

#include "dem/contact_list.hpp"
#include "dem/material.hpp"
#include "dem/particles.hpp"
#include "dem/share_plan.hpp"
#include "dem/touch_filter.hpp"
#include "dem/walls.hpp"

namespace triax::dem {

// Everything a restart needs: stepping a System built from state() gives
// the same bits as stepping the original.
struct SystemState {
  ParticleSet particles;
  Walls walls;
  Material material;
  Numerics numerics;
  std::vector<Pair> history_pairs;          // sorted by (i, j)
  std::vector<Vec3> history_shear_force;    // tangential force on j, N
  double time = 0.0;
  std::uint64_t step = 0;
};

// Below this many particles a step runs on one thread (default 3000: two
// threads gained nothing below ~2,500 on 2 cores). Process-wide;
// tests lower it to check on small systems that the thread count changes
// no bit.
std::int64_t parallel_minimum_particles();
void set_parallel_minimum_particles(std::int64_t particles);
class ScopedParallelMinimum {
 public:
  explicit ScopedParallelMinimum(std::int64_t particles) : saved_(parallel_minimum_particles()) {
    set_parallel_minimum_particles(particles);
  }
  ~ScopedParallelMinimum() { set_parallel_minimum_particles(saved_); }
  ScopedParallelMinimum(const ScopedParallelMinimum&) = delete;
  ScopedParallelMinimum& operator=(const ScopedParallelMinimum&) = delete;

 private:
  std::int64_t saved_;
};

// Renumbering. Particles move, and in a long run the order they were
// numbered in (along a Z-order curve, space_order.hpp) decays: neighbours
// get distant indices, their data leave the cache and more pairs cross a
// thread's share (measured on 20k binary spheres, orders made from
// positions off by 0.5, 1 and 2 d_max: one thread 3 %, 7 % and 10 %
// slower, two threads 12 %, 30 % and 50 %). So every kRenumberCheckSteps
// steps a System of at least kRenumberMinimumParticles compares the index
// distance of its overlapping pairs (overlapping_pair_gap) with what a
// fresh curve order would give, and renumbers along that order when the
// present one is more than kDecayedGapRatio times worse. The test and the
// new order are functions of the state alone, so 1 and N threads, and a
// run resumed from any state, renumber at the same steps to the same
// order. Ids go with the particles (ParticleSet::id).
inline constexpr std::uint64_t kRenumberCheckSteps = 1000;
inline constexpr std::size_t kRenumberMinimumParticles = 4096;
inline constexpr double kDecayedGapRatio = 1.5;

class System {
 public:
  // Validates everything (InputError naming the quantity and range).
  System(ParticleSet particles, Walls walls, const Material& material, const Numerics& numerics);
  explicit System(const SystemState& state);

  void step();
  void run(std::uint64_t steps);

  SystemState state() const;

  const ParticleSet& particles() const { return particles_; }
  const Walls& walls() const { return walls_; }
  // Wall velocities and controls may be changed between steps.
  Walls& walls() { return walls_; }
  const ContactList& contacts() const { return contacts_; }
  const Material& material() const { return material_; }
  const Numerics& numerics() const { return numerics_; }
  // Inter-particle friction may change between stages (pack at 0, then 0.5).
  void set_friction(double friction);
  // Set all velocities to zero (e.g. after generation); forces stay as they are.
  void stop_motion();

  double timestep() const { return dt_; }
  // The limit that timestep_safety multiplies: sqrt(m_min / k_max), s.
  double critical_timestep() const { return dt_critical_; }
  double time() const { return time_; }
  std::uint64_t step_count() const { return step_; }
  std::uint64_t neighbour_rebuilds() const { return rebuilds_; }
  std::uint64_t renumberings() const { return renumberings_; }

  // Results of the last force evaluation, per particle (before damping).
  const std::vector<Vec3>& force() const { return force_; }
  const std::vector<Vec3>& torque() const { return torque_; }
  double mass(std::size_t p) const { return 1.0 / inv_mass_[p]; }      // scaled by density_scale
  double inertia(std::size_t p) const { return 1.0 / inv_inertia_[p]; }
  double stiffness(std::size_t p) const { return stiffness_[p]; }       // k_i = k0 r_i
  // Normal stiffness of particle p against a wall (ball_wall_stiffness).
  double wall_contact_stiffness(std::size_t p) const;

 private:
  void validate_geometry() const;
  void derive_particle_properties();
  bool skin_used_up() const;
  // The threads a step and a rebuild run on (parallel_minimum_particles).
  int team_size() const;
  void rebuild_neighbours();
  // Renumbering (above): the test, and the renumbering itself.
  void renumber_if_decayed();
  void renumber(const std::vector<std::size_t>& order);
  // At friction 0 the tangential law, the torques and the spins drop out
  // (the same bits, a fraction of the work).
  // Pair forces, then each particle's sums, wall forces and motion, in
  // one parallel region per step; the parts below work on a share of the
  // particles (share_plan.hpp).
  template <bool Frictionless>
  void advance_particles();
  // Share s's force and torque sums: its boundary pairs (both sides), then
  // its rows.
  template <bool Frictionless>
  void sum_pair_forces(int s);
  // The boundary pairs of share s's rows, i's side: loads kept by slot.
  template <bool Frictionless>
  void evaluate_outgoing(int s);
  // The boundary pairs whose j is in share s, j's side, summed into j.
  template <bool Frictionless>
  void sum_incoming(int s);
  // The wall forces on particles [first, last), each candidate's kept.
  void wall_forces_on(std::int64_t first, std::int64_t last);
  void total_wall_forces();  // the walls' totals, from the kept forces
  template <bool Frictionless>
  double integrate(std::int64_t first, std::int64_t last);  // returns max |v|^2
  void update_servos();
  void move_walls();

  ParticleSet particles_;
  Walls walls_;
  Material material_;
  Numerics numerics_;
  ContactList contacts_;
  // The neighbour search's memory, and the storage it fills next (the
  // candidates before the last rebuild): kept, so a rebuild touches no
  // fresh pages.
  NeighbourSearch search_;
  std::vector<Pair> found_pairs_;

  std::vector<double> inv_mass_, inv_inertia_, stiffness_;
  // 1/m dt and 1/I dt per component (3 per particle), for integration.hpp.
  std::vector<double> translation_scale_, rotation_scale_;
  std::vector<Vec3> force_, torque_;
  std::vector<std::int32_t> wall_candidates_[kWallCount];  // ascending
  std::vector<double> wall_candidate_force_[kWallCount];   // N, by candidate, this step
  std::vector<double> wall_candidate_stiffness_[kWallCount];  // N/m, by candidate (wall_contact_stiffness)
  SharePlan plan_;  // until the next rebuild or rebalance
  TouchFilter touch_filter_ = nullptr;  // the pair loop's pre-test, or none (touch_filter.hpp)
  // What the filter reads: each particle's centre and radius, refreshed
  // after each share moves (only while there is a filter).
  std::vector<PackedSphere> packed_;
  void pack_spheres(std::int64_t first, std::int64_t last);
  // Shares are cut in proportion to each thread's measured speed: the cores
  // of a machine need not be equal (on a 2-core VM here one stepped 27 %
  // slower than the other). The cut changes no result.
  void plan_shares_for(int threads);
  void rebalance_shares();
  std::vector<double> thread_speed_;  // relative; 1 until measured
  struct alignas(64) ThreadClock {
    double busy = 0.0;  // s in the team, since the plan or the last rebalance
  };
  std::vector<ThreadClock> clock_;
  int steps_since_balance_ = 0;
  // Boundary pairs (share_plan.hpp) are evaluated twice, by the thread of
  // i's share and by that of j's, each from the ghosts and with its own
  // copy of the pair's contact state. The same inputs give the same bits on
  // both sides, so a step needs no barrier between the boundary pairs and
  // the sums, and no load crosses between cores: only the ghosts do
  // (README, "Two threads").
  //
  // Pairs over the ghosts (places in plan_.ghost_particle) with their
  // contact state, copied from contacts_ by the plan.
  struct GhostPairs {
    std::vector<Pair> pairs;
    std::vector<double> normal_stiffness;
    std::vector<Vec3> shear_force;
    std::vector<Touching> touching;
  };
  GhostPairs outgoing_;  // by slot of plan_.boundary_pairs: i's side
  GhostPairs incoming_;  // by place in plan_.incoming: j's side
  // i's side returns its contact state to share s's rows of contacts_
  // (which the other side never writes) after each step.
  void return_boundary_history(int s);
  // i's side of a boundary pair's load, kept by slot until its place in
  // the row, stamped with the step (a pair not touching this step writes
  // none), so the row need not read the pair's touching flag.
  struct PairLoad {
    Vec3 force_on_j, torque_i;  // the torque terms lever (n x f_s)
    std::uint64_t step;
  };
  std::vector<PairLoad> boundary_load_;
  // Copies of plan_.ghost_particle's state, what the boundary pairs read,
  // in two buffers: a step reads ghosts_[ghost_buffer_], the particles'
  // state before it, while each share's thread writes its own ghosts into
  // the other buffer after moving them. So a thread still reading another
  // share's ghosts never sees that share's next state, and the threads
  // share these compact arrays rather than scattered lines of each
  // other's particles.
  struct GhostState {
    std::vector<Vec3> position, velocity, spin;
  };
  GhostState ghosts_[2];
  int ghost_buffer_ = 0;
  std::vector<double> ghost_radius_;
  template <bool Frictionless>
  void copy_ghosts(int s, GhostState& into);

  double dt_ = 0.0, dt_critical_ = 0.0, skin_ = 0.0;
  double time_ = 0.0;
  std::uint64_t step_ = 0, rebuilds_ = 0, renumberings_ = 0;
  // Upper bounds on how far particles and walls moved since the last rebuild.
  double particle_travel_ = 0.0, wall_travel_ = 0.0;
  double max_speed_ = 0.0;
};

}  // namespace triax::dem
