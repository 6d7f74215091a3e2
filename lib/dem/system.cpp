#include "dem/system.hpp"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <numbers>
#include <sstream>

#include "core/input_error.hpp"
#include "dem/contact_batch.hpp"
#include "dem/linear_contact.hpp"

namespace triax::dem {
namespace {

// Below this many particles a step runs on one thread: waking a team
// costs more than the work. Measured on 2 cores (triax-bench on Table 3
// packings at rest): two threads were slower than one at 1,071 and 3,791
// particles (0.74x, 0.81x), even at 4,591 (1.03x) and faster from 4,224
// up (1.22x; 1.57x at 9,265). Results do not depend on it (each element
// is computed the same way on any thread).
std::atomic<std::int64_t> parallel_minimum{4096};

// A wall candidate's stored force where it does not touch (a touching
// one's is >= 0).
constexpr double kNotTouching = -1.0;

double sign(double v) { return (v > 0.0) - (v < 0.0); }

// Local (non-viscous) damping of one degree of freedom: F + F_d with
// F_d = -alpha |F| sign(v) (PHYSICS.md).
double damped(double f, double v, double alpha) { return f - alpha * std::abs(f) * sign(v); }

[[noreturn]] void refuse(const std::string& what) { throw InputError(what); }

}  // namespace

std::int64_t parallel_minimum_particles() { return parallel_minimum.load(); }
void set_parallel_minimum_particles(std::int64_t particles) { parallel_minimum.store(particles); }

System::System(ParticleSet particles, Walls walls, const Material& material, const Numerics& numerics)
    : particles_(std::move(particles)), walls_(walls), material_(material), numerics_(numerics) {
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
    if (contacts_.touching[k] || contacts_.shear_force[k] != Vec3::Zero()) {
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
}

void System::stop_motion() {
  std::fill(particles_.velocity.begin(), particles_.velocity.end(), Vec3::Zero());
  std::fill(particles_.angular_velocity.begin(), particles_.angular_velocity.end(), Vec3::Zero());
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
  contacts_.rebuild(find_pairs(particles_.position, particles_.radius, lo, hi, skin_), particles_.size());
  contacts_.set_normal_stiffness(stiffness_, material_.stiffness_reading);
  for (int w = 0; w < kWallCount; ++w) {
    auto& list = wall_candidates_[w];
    list.clear();
    for (std::size_t p = 0; p < particles_.size(); ++p) {
      const double gap = -wall_overlap(w, walls_.position[w], particles_.position[p], particles_.radius[p]);
      if (gap < skin_) list.push_back(static_cast<std::int32_t>(p));
    }
  }
  shares_.clear();  // the work per particle has changed
  particle_travel_ = 0.0;
  wall_travel_ = 0.0;
  ++rebuilds_;
}

std::vector<std::int64_t> System::balanced_shares(int count) const {
  // Work per particle p, in instructions measured with callgrind on a
  // dense binary packing: evaluating the pairs it owns (it is their i),
  // summing all its pairs, and integrating it. Share 0 also sums the walls.
  constexpr std::int64_t kOwnPair = 130, kSumPair = 17, kParticle = 150, kWallCandidate = 30;
  const auto n = static_cast<std::int64_t>(particles_.size());
  const ContactList& c = contacts_;
  const auto cost = [&](std::int64_t p) {
    const std::int64_t own = c.first_as_i[p + 1] - c.first_as_i[p];
    const std::int64_t below = c.as_j_offset[p + 1] - c.as_j_offset[p];
    return kOwnPair * own + kSumPair * (own + below) + kParticle;
  };
  std::int64_t walls = 0;
  for (const auto& list : wall_candidates_) walls += kWallCandidate * static_cast<std::int64_t>(list.size());
  std::int64_t total = walls;
  for (std::int64_t p = 0; p < n; ++p) total += cost(p);
  std::vector<std::int64_t> share(static_cast<std::size_t>(count) + 1, n);
  share[0] = 0;
  std::int64_t done = walls;
  int s = 1;
  for (std::int64_t p = 0; p < n && s < count; ++p) {
    done += cost(p);
    while (s < count && done * count >= total * s) share[s++] = p + 1;
  }
  return share;
}

template <bool Frictionless>
void System::evaluate_pair_forces(std::int64_t first, std::int64_t last) {
  const Vec3* x = particles_.position.data();
  const Vec3* v = particles_.velocity.data();
  const Vec3* w = particles_.angular_velocity.data();
  const double* r = particles_.radius.data();
  const double mu = material_.friction;
  const double dt = dt_;
  const Pair* pairs = contacts_.pairs().data();
  ContactList& c = contacts_;
  // The frictional law runs on batches of touching pairs (contact_batch.hpp):
  // the same bits as one pair at a time, several pairs per instruction.
  ContactBatch batch;
  const auto empty_batch = [&] {
    evaluate_contact_batch(batch, mu, dt);
    for (int l = 0; l < batch.count; ++l) {
      const std::int64_t k = batch.pair[l];
      c.shear_force[k] = Vec3(batch.fsx[l], batch.fsy[l], batch.fsz[l]);
      c.force_on_j[k] = Vec3(batch.fx[l], batch.fy[l], batch.fz[l]);
      c.torque_terms[k] = ContactList::TorqueTerms{Vec3(batch.tix[l], batch.tiy[l], batch.tiz[l]),
                                                   Vec3(batch.tjx[l], batch.tjy[l], batch.tjz[l])};
    }
    batch.count = 0;
  };
  for (std::int64_t k = first; k < last; ++k) {
    const std::int32_t i = pairs[k].i, j = pairs[k].j;
    const Vec3 branch = x[j] - x[i];
    const double dist2 = branch.squaredNorm();
    const double rsum = r[i] + r[j];
    if (dist2 >= rsum * rsum) {
      // Apart: the contact and its history end (nothing to clear if it
      // already had neither).
      if (c.touching[k]) {
        c.touching[k] = 0;
        c.shear_force[k].setZero();
        c.force_on_j[k].setZero();
        c.torque_terms[k] = ContactList::TorqueTerms{Vec3::Zero(), Vec3::Zero()};
      }
      continue;
    }
    c.touching[k] = 1;
    if constexpr (Frictionless) {
      c.shear_force[k].setZero();
      // The torque terms are left as they are: the frictionless gather
      // does not read them, and a frictional step rewrites every touching
      // pair's before its gather.
      c.force_on_j[k] = frictionless_contact_force_on_j(branch, std::sqrt(dist2), r[i], r[j], c.normal_stiffness[k]);
    } else {
      batch.add(k, branch, dist2, r[i], r[j], c.normal_stiffness[k], v[i], v[j], w[i], w[j], c.shear_force[k]);
      if (batch.full()) empty_batch();
    }
  }
  if constexpr (!Frictionless)
    if (batch.count > 0) empty_batch();
}

template <bool Frictionless>
void System::gather_forces(std::int64_t first, std::int64_t last) {
  const ContactList& c = contacts_;
  const Vec3* fj = c.force_on_j.data();
  const ContactList::TorqueTerms* tt = c.torque_terms.data();
  for (std::int64_t p = first; p < last; ++p) {
    Vec3 f = Vec3::Zero(), t = Vec3::Zero();
    // Partners below p (p is the pair's j), then above (p is its i).
    for (std::int64_t e = c.as_j_offset[p]; e < c.as_j_offset[p + 1]; ++e) {
      const std::int64_t k = c.as_j[e];
      f += fj[k];
      if constexpr (!Frictionless) t -= tt[k].j;
    }
    for (std::int64_t k = c.first_as_i[p]; k < c.first_as_i[p + 1]; ++k) {
      f -= fj[k];
      if constexpr (!Frictionless) t -= tt[k].i;
    }
    force_[p] = f;
    torque_[p] = t;
  }
}

void System::measure_wall_forces() {
  // Walls in order and particles ascending: a fixed summation order for the
  // wall totals. Each candidate's force is kept for apply_wall_forces
  // (kNotTouching where it does not touch).
  for (int w = 0; w < kWallCount; ++w) {
    double total = 0.0, k_total = 0.0;
    int count = 0;
    const std::vector<std::int32_t>& list = wall_candidates_[w];
    std::vector<double>& forces = wall_candidate_force_[w];
    forces.resize(list.size());
    for (std::size_t c = 0; c < list.size(); ++c) {
      const std::int32_t p = list[c];
      const double overlap = wall_overlap(w, walls_.position[w], particles_.position[p], particles_.radius[p]);
      forces[c] = kNotTouching;
      if (overlap <= 0.0) continue;
      const double kn = wall_contact_stiffness(p);
      forces[c] = normal_force(kn, overlap);
      total += forces[c];
      k_total += kn;
      ++count;
    }
    walls_.normal_force[w] = total;
    walls_.contact_stiffness[w] = k_total;
    walls_.contact_count[w] = count;
  }
}

void System::apply_wall_forces(std::int64_t first, std::int64_t last) {
  // Walls in order, so a particle touching two walls adds them in one order.
  for (int w = 0; w < kWallCount; ++w) {
    const int a = wall_axis(w);
    const double s = wall_inward_sign(w);
    const std::vector<std::int32_t>& list = wall_candidates_[w];
    const std::vector<double>& forces = wall_candidate_force_[w];
    // The candidates are ascending: this share's are one run.
    const auto begin = std::lower_bound(list.begin(), list.end(), first);
    const auto end = std::lower_bound(begin, list.end(), last);
    for (auto c = static_cast<std::size_t>(begin - list.begin()); c < static_cast<std::size_t>(end - list.begin()); ++c)
      if (forces[c] != kNotTouching) force_[list[c]][a] += s * forces[c];
  }
}

template <bool Frictionless>
double System::integrate(std::int64_t first, std::int64_t last) {
  const double alpha = material_.damping;
  const double dt = dt_;
  Vec3* x = particles_.position.data();
  Vec3* v = particles_.velocity.data();
  Vec3* w = particles_.angular_velocity.data();
  double max_speed2 = 0.0;
  for (std::int64_t p = first; p < last; ++p) {
    const double im = inv_mass_[p] * dt, ii = inv_inertia_[p] * dt;
    // Component by component in plain doubles: an Eigen vector built here
    // went through the stack, stored as scalars and loaded whole, and the
    // load waited on the stores (perf: a third of this loop).
    const double vx = v[p][0] + damped(force_[p][0], v[p][0], alpha) * im;
    const double vy = v[p][1] + damped(force_[p][1], v[p][1], alpha) * im;
    const double vz = v[p][2] + damped(force_[p][2], v[p][2], alpha) * im;
    // Without friction the torque is zero and leaves the spin as it is.
    if constexpr (!Frictionless)
      for (int d = 0; d < 3; ++d) w[p][d] += damped(torque_[p][d], w[p][d], alpha) * ii;
    v[p][0] = vx, v[p][1] = vy, v[p][2] = vz;
    x[p][0] += vx * dt, x[p][1] += vy * dt, x[p][2] += vz * dt;
    max_speed2 = std::max(max_speed2, vx * vx + vy * vy + vz * vz);
  }
  return max_speed2;
}

template <bool Frictionless>
void System::advance_particles() {
  const auto n = static_cast<std::int64_t>(particles_.size());
  const int threads = n >= parallel_minimum.load(std::memory_order_relaxed) ? omp_get_max_threads() : 1;
  if (shares_.size() != static_cast<std::size_t>(threads) + 1) shares_ = balanced_shares(threads);
  const std::int64_t* share = shares_.data();
  const std::int64_t* first_pair = contacts_.first_as_i.data();
  double max_speed2 = 0.0;
  // One team per step and one barrier, between the pair forces and the
  // sums. Each thread evaluates the pairs whose i is in its share of the
  // particles, then sums, adds the walls to and moves that share: the
  // pairs a particle sums were mostly written by its own thread, and the
  // shares are balanced by measured work (balanced_shares). The wall
  // totals are summed by thread 0 before the positions move. A smaller
  // team than asked for takes every team-th share; nothing depends on the
  // split.
#pragma omp parallel num_threads(threads) reduction(max : max_speed2)
  {
    const int t = omp_get_thread_num(), team = omp_get_num_threads();
    if (t == 0) measure_wall_forces();
    for (int s = t; s < threads; s += team)
      evaluate_pair_forces<Frictionless>(first_pair[share[s]], first_pair[share[s + 1]]);
#pragma omp barrier
    for (int s = t; s < threads; s += team) {
      gather_forces<Frictionless>(share[s], share[s + 1]);
      apply_wall_forces(share[s], share[s + 1]);
      max_speed2 = std::max(max_speed2, integrate<Frictionless>(share[s], share[s + 1]));
    }
  }
  max_speed_ = std::sqrt(max_speed2);
  particle_travel_ += max_speed_ * dt_;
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

void System::step() {
  if (skin_used_up()) rebuild_neighbours();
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
