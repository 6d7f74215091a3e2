#include "dem/system.hpp"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <numbers>
#include <numeric>
#include <sstream>

#include "core/input_error.hpp"
#include "dem/contact_batch.hpp"
#include "dem/integration.hpp"
#include "dem/linear_contact.hpp"
#include "dem/space_order.hpp"
#include "dem/touch_filter.hpp"

namespace triax::dem {
namespace {

// Below this many particles a step runs on one thread: the data fit one
// core's caches and a team costs more than it shares. Measured on 2 cores
// (triax-bench --case binary --particles N at rest, both of the VM's
// phases), since the step lost its barrier (a6ffb73): two threads against
// one 0.87-1.4x at 1,003 and 2,006 particles, 0.91-0.99x at 2,499, and
// 1.1-1.66x at 2,992 and 3,502 (the slow phase giving the lower end).
// With a barrier per step it was 4,096 (0.81x at 3,791). Results do not
// depend on it (each element is computed the same way on any thread).
std::atomic<std::int64_t> parallel_minimum{3000};

// A wall candidate's stored force where it does not touch (a touching
// one's is >= 0).
constexpr double kNotTouching = -1.0;

// A boundary load's stamp before any step has written it.
constexpr std::uint64_t kNoStep = ~std::uint64_t{0};

[[noreturn]] void refuse(const std::string& what) { throw InputError(what); }

}  // namespace

std::int64_t parallel_minimum_particles() { return parallel_minimum.load(); }
void set_parallel_minimum_particles(std::int64_t particles) { parallel_minimum.store(particles); }

System::System(ParticleSet particles, Walls walls, const Material& material, const Numerics& numerics)
    : particles_(std::move(particles)), walls_(walls), material_(material), numerics_(numerics) {
  // Particles made without ids (a state written before ids existed) are
  // who their index says.
  if (particles_.id.empty()) {
    particles_.id.resize(particles_.size());
    std::iota(particles_.id.begin(), particles_.id.end(), std::int64_t{0});
  }
  validate(material_);
  validate(numerics_);
  validate_geometry();
  derive_particle_properties();
  rebuild_neighbours();
}

System::System(const SystemState& s) : System(s.particles, s.walls, s.material, s.numerics) {
  for (std::size_t k = 1; k < s.history_pairs.size(); ++k) {
    const Pair& a = s.history_pairs[k - 1];
    const Pair& b = s.history_pairs[k];
    if (!(a.i < b.i || (a.i == b.i && a.j < b.j)))
      refuse("contact history: pairs must be unique and sorted by (i, j)");
  }
  const auto n = static_cast<std::int32_t>(particles_.size());
  for (const Pair& p : s.history_pairs)
    if (p.i < 0 || p.j >= n || p.i >= p.j)
      refuse("contact history: pair (" + std::to_string(p.i) + ", " + std::to_string(p.j) +
             ") is not a pair of particle indices i < j < " + std::to_string(n));
  if (s.history_pairs.size() != s.history_shear_force.size())
    refuse("contact history: pair and shear force counts differ");
  const std::size_t missing = contacts_.restore_history(s.history_pairs, s.history_shear_force);
  if (missing > 0)
    refuse("contact history: " + std::to_string(missing) +
           " stored contacts are farther apart than the neighbour skin");
  time_ = s.time;
  step_ = s.step;
}

SystemState System::state() const {
  SystemState s{particles_, walls_, material_, numerics_, {}, {}, time_, step_};
  for (std::size_t k = 0; k < contacts_.size(); ++k)
    if (contacts_.touching[k] == Touching::yes || contacts_.shear_force[k] != Vec3::Zero()) {
      s.history_pairs.push_back(contacts_.pairs()[k]);
      s.history_shear_force.push_back(contacts_.shear_force[k]);
    }
  return s;
}

void System::validate_geometry() const {
  const std::size_t n = particles_.size();
  if (particles_.position.size() != n || particles_.velocity.size() != n ||
      particles_.angular_velocity.size() != n || particles_.fraction.size() != n)
    refuse("particles: position, velocity, angular velocity, radius and fraction must have one entry per particle");
  if (n >= static_cast<std::size_t>(INT32_MAX)) refuse("particles: at most 2^31 - 2 particles");
  if (particles_.id.size() != n) refuse("particles: id must have one entry per particle");
  if (const std::string fault = id_fault(particles_.id); !fault.empty()) refuse("particles: the id list " + fault);
  for (int a = 0; a < 3; ++a)
    if (!(walls_.length(a) > 0) || !std::isfinite(walls_.length(a)))
      refuse("walls: the box length along axis " + std::to_string(a) + " must be in (0, inf)");
  for (std::size_t p = 0; p < n; ++p) {
    const double r = particles_.radius[p];
    if (!(r > 0) || !std::isfinite(r)) {
      std::ostringstream m;
      m << "particle " << p << ": radius = " << r << " m is outside the allowed range (0, inf)";
      refuse(m.str());
    }
    for (int a = 0; a < 3; ++a) {
      const double x = particles_.position[p][a];
      if (!(x > walls_.position[2 * a] && x < walls_.position[2 * a + 1])) {
        std::ostringstream m;
        m << "particle " << p << ": centre coordinate " << "xyz"[a] << " = " << x
          << " m is outside the walls, allowed range (" << walls_.position[2 * a] << ", "
          << walls_.position[2 * a + 1] << ")";
        refuse(m.str());
      }
    }
    if (!particles_.velocity[p].allFinite() || !particles_.angular_velocity[p].allFinite())
      refuse("particle " + std::to_string(p) + ": velocity must be finite");
  }
  for (int w = 0; w < kWallCount; ++w) {
    const WallControl& c = walls_.control[w];
    if (!std::isfinite(walls_.velocity[w])) refuse("wall " + std::to_string(w) + ": velocity must be finite");
    if (!c.servo) continue;
    if (!(c.gain_factor > 0 && c.gain_factor <= 1))
      refuse("wall " + std::to_string(w) + ": servo gain factor must be in (0, 1]");
    if (!(c.max_speed > 0) || !std::isfinite(c.max_speed))
      refuse("wall " + std::to_string(w) + ": servo speed cap must be in (0, inf) m/s");
    if (!(c.target_stress >= 0) || !std::isfinite(c.target_stress))
      refuse("wall " + std::to_string(w) + ": servo target stress must be in [0, inf) Pa");
  }
}

void System::derive_particle_properties() {
  const std::size_t n = particles_.size();
  inv_mass_.resize(n);
  inv_inertia_.resize(n);
  stiffness_.resize(n);
  force_.assign(n, Vec3::Zero());
  torque_.assign(n, Vec3::Zero());
  double r_min = INFINITY, r_max = 0.0;
  for (std::size_t p = 0; p < n; ++p) {
    const double r = particles_.radius[p];
    const double m = numerics_.density_scale * material_.density * 4.0 / 3.0 * std::numbers::pi * r * r * r;
    inv_mass_[p] = 1.0 / m;
    inv_inertia_[p] = 1.0 / (0.4 * m * r * r);
    stiffness_[p] = material_.stiffness_per_radius * r;
    r_min = std::min(r_min, r);
    r_max = std::max(r_max, r);
  }
  if (n == 0) r_min = r_max = 1.0;
  // The smallest particle is the lightest; its stiffest possible contact is
  // with the largest particle or with a wall (PHYSICS.md).
  const double k0 = material_.stiffness_per_radius;
  const double m_min = numerics_.density_scale * material_.density * 4.0 / 3.0 * std::numbers::pi * r_min * r_min * r_min;
  const StiffnessReading reading = material_.stiffness_reading;
  const double k_max = std::max(ball_ball_stiffness(reading, k0 * r_min, k0 * r_max),
                                ball_wall_stiffness(reading, k0 * r_min, material_.wall_stiffness));
  dt_critical_ = std::sqrt(m_min / k_max);
  dt_ = numerics_.timestep_safety * dt_critical_;
  translation_scale_.resize(3 * n);
  rotation_scale_.resize(3 * n);
  for (std::size_t p = 0; p < n; ++p)
    for (std::size_t d = 0; d < 3; ++d) {
      translation_scale_[3 * p + d] = inv_mass_[p] * dt_;
      rotation_scale_[3 * p + d] = inv_inertia_[p] * dt_;
    }
  skin_ = numerics_.neighbour_skin * r_min;
}

double System::wall_contact_stiffness(std::size_t p) const {
  return ball_wall_stiffness(material_.stiffness_reading, stiffness_[p], material_.wall_stiffness);
}

void System::set_friction(double friction) {
  Material m = material_;
  m.friction = friction;
  validate(m);
  material_ = m;
  plan_ = SharePlan{};  // frictionless steps left the ghosts' velocities behind
}

void System::stop_motion() {
  std::fill(particles_.velocity.begin(), particles_.velocity.end(), Vec3::Zero());
  std::fill(particles_.angular_velocity.begin(), particles_.angular_velocity.end(), Vec3::Zero());
  plan_ = SharePlan{};  // the next step plans again and copies the ghosts anew
}

int System::team_size() const {
  const auto n = static_cast<std::int64_t>(particles_.size());
  return n >= parallel_minimum.load(std::memory_order_relaxed) ? omp_get_max_threads() : 1;
}

bool System::skin_used_up() const {
  // A pair closes by at most twice a particle's travel, a particle-wall gap
  // by a particle's travel plus the wall's.
  return 2.0 * particle_travel_ >= skin_ || particle_travel_ + wall_travel_ >= skin_;
}

void System::rebuild_neighbours() {
  Vec3 lo, hi;
  for (int a = 0; a < 3; ++a) {
    lo[a] = walls_.position[2 * a];
    hi[a] = walls_.position[2 * a + 1];
  }
  search_.find(particles_.position, particles_.radius, lo, hi, skin_, found_pairs_);
  // The rest on the step's team too: serial, it was a quarter of a
  // rebuild on two threads (binary 20k, pack: 1.5 of 7 ms).
  const auto n = static_cast<std::int64_t>(particles_.size());
  const int threads = team_size();
  contacts_.rebuild(found_pairs_, particles_.size(), threads);
  contacts_.set_normal_stiffness(stiffness_, material_.stiffness_reading, threads);
  // The pair loop's pre-test where most candidates stay apart (it changes
  // no bit, only which pairs the loop need not look at).
  const std::vector<Pair>& pairs = contacts_.pairs();
  const auto candidates = static_cast<std::int64_t>(pairs.size());
  std::int64_t overlapping = 0;
#pragma omp parallel for num_threads(threads) schedule(static) reduction(+ : overlapping)
  for (std::int64_t k = 0; k < candidates; ++k) overlapping += particles_.overlap(pairs[k].i, pairs[k].j);
  const bool mostly_apart = static_cast<double>(overlapping) <
                            kTouchFilterBelowOverlapShare * static_cast<double>(contacts_.size());
  touch_filter_ = mostly_apart ? touch_filter() : nullptr;
  if (touch_filter_ != nullptr) packed_.resize(particles_.size());
#pragma omp parallel num_threads(threads)
  {
    if (touch_filter_ != nullptr) {
      const int team = omp_get_num_threads(), t = omp_get_thread_num();
      pack_spheres(n * t / team, n * (t + 1) / team);
    }
    // A wall per thread at a time: each list in particle order.
#pragma omp for schedule(static)
    for (int w = 0; w < kWallCount; ++w) {
      auto& list = wall_candidates_[w];
      list.clear();
      for (std::int64_t p = 0; p < n; ++p) {
        const double gap = -wall_overlap(w, walls_.position[w], particles_.position[p], particles_.radius[p]);
        if (gap < skin_) list.push_back(static_cast<std::int32_t>(p));
      }
      wall_candidate_stiffness_[w].resize(list.size());
      wall_candidate_force_[w].resize(list.size());
      for (std::size_t c = 0; c < list.size(); ++c) wall_candidate_stiffness_[w][c] = wall_contact_stiffness(list[c]);
    }
  }
  plan_ = SharePlan{};  // the work per particle has changed (the threads' speeds stay)
  particle_travel_ = 0.0;
  wall_travel_ = 0.0;
  ++rebuilds_;
}

namespace {

// Evaluates pairs one at a time or, with friction, in batches of touching
// ones (contact_batch.hpp: the same bits, several pairs per instruction),
// and hands each touching pair's load to `emit(k, i, j, force_on_j,
// torque_term_i, torque_term_j)` in the order the pairs were visited. The
// torque terms are lever (n x f_s), which the sums subtract from each
// side's torque; without friction they are zero and not computed.
// An emit that also takes kept results (a boundary pair's, by slot) in
// their place in the order of the pairs.
template <class Emit>
concept TakesKept = requires(Emit& e, std::int64_t slot) { e.kept(slot); };

template <bool Frictionless, class Emit>
class PairEvaluator {
 public:
  // `batch` is the caller's, so that this object's fields stay in
  // registers (a batch handed to the law escapes).
  PairEvaluator(const ParticleSet& ps, ContactList& c, ContactBatch& batch, double friction, double dt, Emit emit)
      : PairEvaluator(ps.position.data(), ps.velocity.data(), ps.angular_velocity.data(), ps.radius.data(),
                      c.pairs().data(), c.normal_stiffness.data(), c.shear_force.data(), c.touching.data(), batch,
                      friction, dt, emit) {}
  // Particles and pairs given as arrays: visit's k indexes the pair arrays,
  // its i and j the particle arrays.
  PairEvaluator(const Vec3* x, const Vec3* v, const Vec3* w, const double* r, const Pair* pairs, const double* kn,
                Vec3* shear, Touching* touching, ContactBatch& batch, double friction, double dt, Emit emit)
      : x_(x),
        v_(v),
        w_(w),
        r_(r),
        pairs_(pairs),
        kn_(kn),
        shear_(shear),
        touching_(touching),
        batch_(batch),
        mu_(friction),
        dt_(dt),
        emit_(emit) {
    batch_.count = 0;
  }

  void visit(std::int64_t k, std::int32_t i, std::int32_t j) {
    const Vec3 branch = x_[j] - x_[i];
    const double dist2 = branch.squaredNorm();
    const double rsum = r_[i] + r_[j];
    if (dist2 >= rsum * rsum) {
      // Apart: the contact and its history end (nothing to clear if it
      // already had neither).
      if (touching_[k] == Touching::yes) {
        touching_[k] = Touching::no;
        shear_[k].setZero();
      }
      return;
    }
    touching_[k] = Touching::yes;
    if constexpr (Frictionless) {
      shear_[k].setZero();
      const Vec3 f = frictionless_contact_force_on_j(branch, std::sqrt(dist2), r_[i], r_[j], kn_[k]);
      emit_(k, i, j, f, kZero, kZero);
    } else {
      batch_.add(k, branch, dist2, r_[i], r_[j], kn_[k], v_[i], v_[j], w_[i], w_[j], shear_[k]);
      if (batch_.full()) flush();
    }
  }

  // take(k) for every pair k of [first, last) in order that the touch
  // filter (touch_filter.hpp) lets through; those it drops are apart and
  // hold no history, so visit would do nothing with them.
  template <class Take>
  void for_each_passing(std::int64_t first, std::int64_t last, TouchFilter filter, const PackedSphere* spheres,
                        Take take) {
    for (std::int64_t k = first; k < last; k += 64) {
      const int count = static_cast<int>(std::min<std::int64_t>(64, last - k));
      for (std::uint64_t through = filter(pairs_ + k, spheres, touching_ + k, count); through != 0;
           through &= through - 1)
        take(k + std::countr_zero(through));
    }
  }

  // Hand emit.kept(slot) on for a boundary pair (i, j) once every pair
  // visited before it has been handed on. It may wait for the end of the
  // batch: the pairs visited after it are i's later partners, themselves
  // boundary pairs, and rows after i's, which do not hold i. Flushing the
  // batch at each boundary pair instead left it a quarter full and cost
  // half the batch time again on two threads.
  void then_kept(std::int64_t slot)
    requires TakesKept<Emit>
  {
    if constexpr (Frictionless) {
      emit_.kept(slot);
    } else {
      if (kept_count_ == kKeptCapacity) flush();
      kept_slot_[kept_count_++] = slot;
    }
  }

  // Evaluate what is waiting in the batch and hand it on, then the kept
  // slots waiting with it.
  void flush() {
    if constexpr (!Frictionless) {
      ContactBatch& b = batch_;
      if (b.count > 0) evaluate_contact_batch(b, mu_, dt_);
      for (int l = 0; l < b.count; ++l) {
        const std::int64_t k = b.pair[l];
        shear_[k] = Vec3(b.fsx[l], b.fsy[l], b.fsz[l]);
        emit_(k, pairs_[k].i, pairs_[k].j, Vec3(b.fx[l], b.fy[l], b.fz[l]), Vec3(b.tix[l], b.tiy[l], b.tiz[l]),
              Vec3(b.tjx[l], b.tjy[l], b.tjz[l]));
      }
      b.count = 0;
      if constexpr (TakesKept<Emit>)
        for (int q = 0; q < kept_count_; ++q) emit_.kept(kept_slot_[q]);
      kept_count_ = 0;
    }
  }

 private:
  static inline const Vec3 kZero = Vec3::Zero();
  const Vec3 *x_, *v_, *w_;
  const double* r_;
  const Pair* pairs_;
  const double* kn_;
  Vec3* shear_;
  Touching* touching_;
  ContactBatch& batch_;
  double mu_, dt_;
  Emit emit_;
  // Kept slots waiting with the batch: twice the batch's lanes, so that
  // where the boundary pairs are dense (a row of 3 pairs holds 1 or 2)
  // they rarely flush a batch before it is full. 16 cost 5 % of the rows'
  // time with two shares on one core (binary 20k).
  static constexpr int kKeptCapacity = 2 * ContactBatch::kCapacity;
  int kept_count_ = 0;
  std::int64_t kept_slot_[kKeptCapacity];
};

}  // namespace

namespace {

// The other share's ghosts are read at random, and a line from another core
// takes 40-200 ns on the VM here: asking for the one a pair this far ahead
// will read keeps several on their way (binary 20k on 2 threads, slow
// phase: 0.80-0.82 -> 0.83-0.84 of two independent copies; 8 and 32 ahead
// did as well).
constexpr std::int64_t kGhostPrefetchDistance = 16;

template <bool Frictionless, class Ghosts>
void prefetch_ghost(const Ghosts& g, std::int32_t place) {
  __builtin_prefetch(g.position.data() + place);
  if constexpr (!Frictionless) {
    __builtin_prefetch(g.velocity.data() + place);
    __builtin_prefetch(g.spin.data() + place);
  }
}

// Pairs [first, last) over the ghosts `g`, from `p`'s contact state
// (System::GhostPairs), each load handed to `emit` in order; the ghost of
// the other share (j on i's side, i on j's) is asked for ahead.
enum class OtherShare { j, i };
template <bool Frictionless, class Ghosts, class GhostPairs, class Emit>
void evaluate_ghost_pairs(const Ghosts& g, const double* radius, GhostPairs& p, std::int64_t first, std::int64_t last,
                          OtherShare other, double friction, double dt, Emit emit) {
  ContactBatch batch;
  PairEvaluator<Frictionless, Emit> evaluate(g.position.data(), g.velocity.data(), g.spin.data(), radius,
                                             p.pairs.data(), p.normal_stiffness.data(), p.shear_force.data(),
                                             p.touching.data(), batch, friction, dt, emit);
  for (std::int64_t e = first; e < last; ++e) {
    if (e + kGhostPrefetchDistance < last) {
      const Pair& ahead = p.pairs[e + kGhostPrefetchDistance];
      prefetch_ghost<Frictionless>(g, other == OtherShare::j ? ahead.j : ahead.i);
    }
    evaluate.visit(e, p.pairs[e].i, p.pairs[e].j);
  }
  evaluate.flush();
}

}  // namespace

template <bool Frictionless>
void System::evaluate_outgoing(int s) {
  // The emit: each load kept in its slot.
  struct KeepBySlot {
    PairLoad* load;
    std::uint64_t step;
    void operator()(std::int64_t slot, std::int32_t, std::int32_t, const Vec3& f, const Vec3& ti, const Vec3&) const {
      load[slot] = PairLoad{f, ti, step};
    }
  };
  evaluate_ghost_pairs<Frictionless>(ghosts_[ghost_buffer_], ghost_radius_.data(), outgoing_, plan_.first_boundary[s],
                                     plan_.first_boundary[s + 1], OtherShare::j, material_.friction, dt_,
                                     KeepBySlot{boundary_load_.data(), step_});
}

template <bool Frictionless>
void System::sum_incoming(int s) {
  // The emit: into j, in the order of the places (its partners ascending).
  struct AddToJ {
    Vec3 *force, *torque;
    const SharePlan::Incoming* incoming;
    void operator()(std::int64_t place, std::int32_t, std::int32_t, const Vec3& f, const Vec3&,
                    const Vec3& tj) const {
      const std::int32_t j = incoming[place].particle;
      force[j] += f;
      if constexpr (!Frictionless) torque[j] -= tj;
    }
  };
  evaluate_ghost_pairs<Frictionless>(ghosts_[ghost_buffer_], ghost_radius_.data(), incoming_, plan_.first_incoming[s],
                                     plan_.first_incoming[s + 1], OtherShare::i, material_.friction, dt_,
                                     AddToJ{force_.data(), torque_.data(), plan_.incoming.data()});
}

void System::return_boundary_history(int s) {
  for (std::int64_t e = plan_.first_boundary[s]; e < plan_.first_boundary[s + 1]; ++e) {
    const std::int64_t k = plan_.boundary_pairs[e];
    contacts_.shear_force[k] = outgoing_.shear_force[e];
    contacts_.touching[k] = outgoing_.touching[e];
  }
}

template <bool Frictionless>
void System::sum_pair_forces(int s) {
  const std::int64_t first = plan_.first_particle[s], last = plan_.first_particle[s + 1];
  Vec3* force = force_.data();
  Vec3* torque = torque_.data();
  for (std::int64_t p = first; p < last; ++p) {
    force[p].setZero();
    torque[p].setZero();
  }
  const ContactList& c = contacts_;
  const std::int64_t* boundary = plan_.boundary_pairs.data();
  const PairLoad* kept = boundary_load_.data();
  // The share's boundary pairs, i's side, kept for their places below;
  evaluate_outgoing<Frictionless>(s);
  // partners below the share first (boundary pairs of earlier shares);
  sum_incoming<Frictionless>(s);
  // then every pair of the share's rows in order, each summed into both of
  // its particles as soon as it is evaluated, except the boundary pairs:
  // their kept result goes to i in its place.
  const Pair* pairs = c.pairs().data();
  struct SumIntoBoth {
    Vec3 *force, *torque;
    const Pair* pairs;
    const std::int64_t* boundary;
    const PairLoad* load;
    std::uint64_t step;
    void operator()(std::int64_t, std::int32_t i, std::int32_t j, const Vec3& f, const Vec3& ti,
                    const Vec3& tj) const {
      force[j] += f;
      force[i] -= f;
      if constexpr (!Frictionless) {
        torque[i] -= ti;
        torque[j] -= tj;
      }
    }
    void kept(std::int64_t b) const {
      if (load[b].step != step) return;  // not touching this step
      const std::int32_t i = pairs[boundary[b]].i;
      force[i] -= load[b].force_on_j;
      if constexpr (!Frictionless) torque[i] -= load[b].torque_i;
    }
  };
  ContactBatch batch;
  PairEvaluator<Frictionless, SumIntoBoth> evaluate(particles_, contacts_, batch, material_.friction, dt_,
                                                    SumIntoBoth{force, torque, pairs, boundary, kept, step_});
  std::int64_t k = c.first_as_i[first];
  const std::int64_t end = c.first_as_i[last];
  const std::int64_t last_boundary = plan_.first_boundary[s + 1];
  // The pairs between two boundary pairs are one run: filtered where there
  // is a filter (touch_filter.hpp), so that the filter never reads a
  // boundary pair's j, which the next share's thread moves. In the rows of
  // particles by the cut the runs are a pair or two long, and a call of the
  // filter costs more than the pairs it could skip: runs shorter than this
  // are visited pair by pair (the same bits; with two shares on one core,
  // binary 20k, the rows' time went 5 % down).
  constexpr std::int64_t kShortestFilteredRun = 32;
  for (std::int64_t b = plan_.first_boundary[s];; ++b) {
    const bool at_boundary = b < last_boundary;
    const std::int64_t run_end = at_boundary ? boundary[b] : end;
    if (touch_filter_ == nullptr || run_end - k < kShortestFilteredRun) {
      for (; k < run_end; ++k) evaluate.visit(k, pairs[k].i, pairs[k].j);
    } else {
      evaluate.for_each_passing(k, run_end, touch_filter_, packed_.data(),
                                [&](std::int64_t q) { evaluate.visit(q, pairs[q].i, pairs[q].j); });
      k = run_end;
    }
    if (!at_boundary) break;
    evaluate.then_kept(b);
    ++k;
  }
  evaluate.flush();
}

void System::wall_forces_on(std::int64_t first, std::int64_t last) {
  // Walls in order, so a particle touching two walls adds them in one order.
  // Each candidate's force is kept for total_wall_forces (kNotTouching where
  // it does not touch).
  for (int w = 0; w < kWallCount; ++w) {
    const int a = wall_axis(w);
    const double s = wall_inward_sign(w);
    const std::vector<std::int32_t>& list = wall_candidates_[w];
    const std::vector<double>& stiffness = wall_candidate_stiffness_[w];
    std::vector<double>& forces = wall_candidate_force_[w];
    // The candidates are ascending: this share's are one run.
    const auto begin = std::lower_bound(list.begin(), list.end(), first);
    const auto end = std::lower_bound(begin, list.end(), last);
    for (auto c = static_cast<std::size_t>(begin - list.begin()); c < static_cast<std::size_t>(end - list.begin()); ++c) {
      const std::int32_t p = list[c];
      const double overlap = wall_overlap(w, walls_.position[w], particles_.position[p], particles_.radius[p]);
      forces[c] = kNotTouching;
      if (overlap <= 0.0) continue;
      forces[c] = normal_force(stiffness[c], overlap);
      force_[p][a] += s * forces[c];
    }
  }
}

void System::total_wall_forces() {
  // Walls in order and candidates ascending: a fixed summation order for
  // the totals, whatever the shares.
  for (int w = 0; w < kWallCount; ++w) {
    double total = 0.0, k_total = 0.0;
    int count = 0;
    const std::vector<double>& stiffness = wall_candidate_stiffness_[w];
    const std::vector<double>& forces = wall_candidate_force_[w];
    for (std::size_t c = 0; c < forces.size(); ++c) {
      if (forces[c] == kNotTouching) continue;
      total += forces[c];
      k_total += stiffness[c];
      ++count;
    }
    walls_.normal_force[w] = total;
    walls_.contact_stiffness[w] = k_total;
    walls_.contact_count[w] = count;
  }
}

void System::pack_spheres(std::int64_t first, std::int64_t last) {
  for (std::int64_t p = first; p < last; ++p) {
    const Vec3& x = particles_.position[p];
    packed_[p] = PackedSphere{x.x(), x.y(), x.z(), particles_.radius[p]};
  }
}

template <bool Frictionless>
double System::integrate(std::int64_t first, std::int64_t last) {
  // Component by component over flat arrays (integration.hpp).
  const double fastest =
      damped_update_fastest(particles_.velocity.data()->data(), particles_.position.data()->data(),
                            force_.data()->data(), translation_scale_.data(), material_.damping, dt_, first, last);
  // Without friction the torque is zero and leaves the spin as it is.
  if constexpr (!Frictionless)
    damped_update(particles_.angular_velocity.data()->data(), nullptr, torque_.data()->data(),
                  rotation_scale_.data(), material_.damping, dt_, 3 * first, 3 * last);
  return fastest;
}

template <bool Frictionless>
void System::copy_ghosts(int s, GhostState& into) {
  for (std::int64_t g = plan_.first_ghost[s]; g < plan_.first_ghost[s + 1]; ++g) {
    const std::int32_t p = plan_.ghost_particle[g];
    into.position[g] = particles_.position[p];
    // Without friction the law reads positions only (a change of friction
    // plans again, which copies everything).
    if constexpr (!Frictionless) {
      into.velocity[g] = particles_.velocity[p];
      into.spin[g] = particles_.angular_velocity[p];
    }
  }
}

void System::plan_shares_for(int threads) {
  if (thread_speed_.size() != static_cast<std::size_t>(threads)) thread_speed_.assign(threads, 1.0);
  plan_ = plan_shares(contacts_, static_cast<std::int64_t>(particles_.size()), thread_speed_);
  boundary_load_.assign(plan_.boundary_pairs.size(), PairLoad{Vec3::Zero(), Vec3::Zero(), kNoStep});
  // Both sides' contact state from the rows, i's by slot and j's by place.
  const auto copy = [&](GhostPairs& into, auto slot_at) {
    const std::size_t count = plan_.boundary_pairs.size();
    into.pairs.resize(count);
    into.normal_stiffness.resize(count);
    into.shear_force.resize(count);
    into.touching.resize(count);
    for (std::size_t e = 0; e < count; ++e) {
      const std::int32_t slot = slot_at(e);
      const std::int64_t k = plan_.boundary_pairs[slot];
      into.pairs[e] = plan_.ghost_pair[slot];
      into.normal_stiffness[e] = contacts_.normal_stiffness[k];
      into.shear_force[e] = contacts_.shear_force[k];
      into.touching[e] = contacts_.touching[k];
    }
  };
  copy(outgoing_, [](std::size_t e) { return static_cast<std::int32_t>(e); });
  copy(incoming_, [&](std::size_t e) { return plan_.incoming[e].slot; });
  const std::size_t ghosts = plan_.ghost_particle.size();
  for (GhostState& g : ghosts_) {
    g.position.resize(ghosts);
    g.velocity.resize(ghosts);
    g.spin.resize(ghosts);
  }
  ghost_radius_.resize(ghosts);
  for (std::size_t g = 0; g < ghosts; ++g) ghost_radius_[g] = particles_.radius[plan_.ghost_particle[g]];
  // Each share's by the thread that steps it, from its own particles.
#pragma omp parallel for num_threads(threads) schedule(static, 1)
  for (int s = 0; s < threads; ++s) copy_ghosts<false>(s, ghosts_[ghost_buffer_]);
  clock_.assign(threads, ThreadClock{});
  steps_since_balance_ = 0;
}

void System::rebalance_shares() {
  // Each thread's speed is its share's work (as the cut counts it) over the
  // time it took in the team; the shares are recut when those times differ
  // by more than 5 %. Work the cut does not count (a share's incoming
  // boundary pairs) lowers the measured speed, so the recut makes up for
  // it.
  const int threads = plan_.shares();
  double slowest = 0.0, fastest = INFINITY, mean_rate = 0.0;
  std::vector<double> rate(threads);
  for (int t = 0; t < threads; ++t) {
    const double busy = clock_[t].busy;
    if (!(busy > 0.0) || plan_.work[t] == 0) return plan_shares_for(threads);  // nothing to measure
    rate[t] = static_cast<double>(plan_.work[t]) / busy;
    mean_rate += rate[t] / threads;
    slowest = std::max(slowest, busy);
    fastest = std::min(fastest, busy);
  }
  if (slowest <= 1.05 * fastest) {
    clock_.assign(threads, ThreadClock{});
    steps_since_balance_ = 0;
    return;
  }
  for (int t = 0; t < threads; ++t) thread_speed_[t] = rate[t] / mean_rate;
  plan_shares_for(threads);
}

template <bool Frictionless>
void System::advance_particles() {
  // Measured busy time over this many steps recuts the shares.
  constexpr int kBalanceWindow = 64;
  const int threads = team_size();
  if (plan_.shares() != threads) plan_shares_for(threads);
  const std::int64_t* share = plan_.first_particle.data();
  double max_speed2 = 0.0;
  bool whole_team = true;
  // One team per step and no barrier in it (share_plan.hpp): each thread
  // sums the pairs of its share, the boundary pairs evaluated on both sides
  // from the ghosts, adds the walls' forces on it, moves it and writes its
  // ghosts' next state. The walls' totals are summed after the team, from
  // each candidate's kept force. So no thread reads another share's
  // particle arrays, and only the ghosts cross between cores: every line
  // that crosses costs, three times more where the two are on different
  // core complexes (README, "Two threads").
  // A smaller team than asked for takes every team-th share; nothing
  // depends on the split.
  GhostState& next_ghosts = ghosts_[1 - ghost_buffer_];
#pragma omp parallel num_threads(threads) reduction(max : max_speed2)
  {
    const int t = omp_get_thread_num(), team = omp_get_num_threads();
    const double starts = threads > 1 ? omp_get_wtime() : 0.0;
    for (int s = t; s < threads; s += team) {
      sum_pair_forces<Frictionless>(s);
      return_boundary_history(s);
      wall_forces_on(share[s], share[s + 1]);
      max_speed2 = std::max(max_speed2, integrate<Frictionless>(share[s], share[s + 1]));
      if (touch_filter_ != nullptr) pack_spheres(share[s], share[s + 1]);
      copy_ghosts<Frictionless>(s, next_ghosts);
    }
    if (team != threads) {
#pragma omp atomic write
      whole_team = false;
    } else if (threads > 1) {
      clock_[t].busy += omp_get_wtime() - starts;
    }
  }
  ghost_buffer_ = 1 - ghost_buffer_;
  total_wall_forces();
  max_speed_ = std::sqrt(max_speed2);
  particle_travel_ += max_speed_ * dt_;
  if (threads > 1 && whole_team && ++steps_since_balance_ == kBalanceWindow) rebalance_shares();
}

void System::update_servos() {
  for (int w = 0; w < kWallCount; ++w) {
    const WallControl& c = walls_.control[w];
    if (!c.servo) continue;
    // PFC servo: v = G (sigma_target - sigma) inward, G = beta A / (k_walls dt),
    // so that one step closes the fraction beta of the stress error.
    double inward = 0.0;
    if (walls_.contact_stiffness[w] > 0.0) {
      const double area = walls_.area(w);
      const double gain = c.gain_factor * area / (walls_.contact_stiffness[w] * dt_);
      inward = std::clamp(gain * (c.target_stress - walls_.stress(w)), -c.max_speed, c.max_speed);
    } else if (c.target_stress > 0.0) {
      inward = c.max_speed;  // nothing touches it yet: approach at the cap
    }
    walls_.velocity[w] = wall_inward_sign(w) * inward;
  }
}

void System::move_walls() {
  double fastest = 0.0;
  for (int w = 0; w < kWallCount; ++w) {
    walls_.position[w] += walls_.velocity[w] * dt_;
    fastest = std::max(fastest, std::abs(walls_.velocity[w]));
  }
  wall_travel_ += fastest * dt_;
}

void System::renumber_if_decayed() {
  // After the skin test: the candidates hold every overlapping pair.
  double r_max = 0.0;
  for (const double r : particles_.radius) r_max = std::max(r_max, r);
  const std::vector<std::size_t> order =
      spatial_order(particles_, 2 * r_max, /*ties_by_position=*/true, numerics_.particle_order);
  const double now = overlapping_pair_gap(particles_, contacts_.pairs());
  const double fresh = overlapping_pair_gap(particles_, contacts_.pairs(), order);
  if (now > kDecayedGapRatio * fresh) renumber(order);
}

void System::renumber(const std::vector<std::size_t>& order) {
  // The state renumbered, stepped on as a restart would be: the same bits
  // as a run resumed from it. What is not state carries over.
  std::vector<double> thread_speed = std::move(thread_speed_);
  const std::uint64_t rebuilds = rebuilds_, renumberings = renumberings_;
  *this = System(reordered(state(), order));
  thread_speed_ = std::move(thread_speed);
  rebuilds_ = rebuilds + 1;
  renumberings_ = renumberings + 1;
}

void System::step() {
  if (skin_used_up()) rebuild_neighbours();
  if (step_ > 0 && step_ % kRenumberCheckSteps == 0 && particles_.size() >= kRenumberMinimumParticles)
    renumber_if_decayed();
  if (material_.friction == 0.0)
    advance_particles<true>();
  else
    advance_particles<false>();
  update_servos();
  move_walls();
  time_ += dt_;
  ++step_;
}

void System::run(std::uint64_t steps) {
  for (std::uint64_t s = 0; s < steps; ++s) step();
}

}  // namespace triax::dem
