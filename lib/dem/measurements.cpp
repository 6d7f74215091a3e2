#include "dem/measurements.hpp"

#include <cmath>
#include <numbers>

#include "dem/contact_visitors.hpp"
#include "dem/linear_contact.hpp"

namespace triax::dem {

ContactStress contact_stress(const System& system) {
  ContactStress s;
  for_each_touching_pair(system, [&](const TouchingPair& t) { s.ball_ball += contact_force(system, t) * t.branch.transpose(); });
  for_each_wall_contact(system, [&](std::size_t p, int w, double overlap) {
    // The contact point is the foot of the perpendicular on the wall plane,
    // which makes the full tensor the walls' boundary integral at rest.
    const int a = wall_axis(w);
    const double fn = normal_force(system.wall_contact_stiffness(p), overlap);
    const double lever = system.particles().radius[p] - overlap;
    s.ball_wall(a, a) += fn * lever;
  });
  const double volume = system.walls().volume();
  s.ball_ball /= volume;
  s.ball_wall /= volume;
  s.total = s.ball_ball + s.ball_wall;
  return s;
}

StressInvariants invariants(const Mat3& sigma) {
  StressInvariants out;
  out.p = sigma.trace() / 3.0;
  out.q = sigma(2, 2) - 0.5 * (sigma(0, 0) + sigma(1, 1));
  out.stress_ratio = out.p != 0.0 ? out.q / out.p : 0.0;
  return out;
}

StressInvariants wall_invariants(const Walls& walls) {
  Mat3 sigma = Mat3::Zero();
  for (int a = 0; a < 3; ++a) sigma(a, a) = walls.axis_stress(a);
  return invariants(sigma);
}

double unbalanced_force_ratio(const System& system) {
  const std::size_t n = system.particles().size();
  if (n == 0) return 0.0;
  double unbalanced = 0.0;
  for (const Vec3& f : system.force()) unbalanced += f.norm();
  double contact = 0.0;
  std::size_t contacts = 0;
  for_each_touching_pair(system, [&](const TouchingPair& t) {
    contact += contact_force(system, t).norm();
    ++contacts;
  });
  for_each_wall_contact(system, [&](std::size_t p, int, double overlap) {
    contact += normal_force(system.wall_contact_stiffness(p), overlap);
    ++contacts;
  });
  if (contacts == 0 || contact == 0.0) return 0.0;
  return (unbalanced / static_cast<double>(n)) / (contact / static_cast<double>(contacts));
}

Energy energy(const System& system) {
  Energy e;
  const ParticleSet& ps = system.particles();
  for (std::size_t p = 0; p < ps.size(); ++p) {
    e.kinetic_translation += 0.5 * system.mass(p) * ps.velocity[p].squaredNorm();
    e.kinetic_rotation += 0.5 * system.inertia(p) * ps.angular_velocity[p].squaredNorm();
  }
  for_each_touching_pair(system, [&](const TouchingPair& t) {
    e.elastic_normal += normal_elastic_energy(t.kn, t.overlap);
    e.elastic_tangential += tangential_elastic_energy(tangential_stiffness(t.kn), system.contacts().shear_force[t.k]);
  });
  for_each_wall_contact(system, [&](std::size_t p, int, double overlap) {
    e.elastic_normal += normal_elastic_energy(system.wall_contact_stiffness(p), overlap);
  });
  return e;
}

std::vector<std::int32_t> coordination_numbers(const System& system) {
  const ParticleSet& ps = system.particles();
  std::vector<std::int32_t> z(ps.size(), 0);
  for_each_touching_pair(system, [&](const TouchingPair& t) {
    ++z[t.pair.i];
    ++z[t.pair.j];
  });
  for_each_wall_contact(system, [&](std::size_t p, int, double) { ++z[p]; });
  return z;
}

double mean_coordination_number(const System& system) {
  const auto z = coordination_numbers(system);
  if (z.empty()) return 0.0;
  double sum = 0.0;
  for (auto v : z) sum += v;
  return sum / static_cast<double>(z.size());
}

double solid_volume(const ParticleSet& particles) {
  double v = 0.0;
  for (double r : particles.radius) v += 4.0 / 3.0 * std::numbers::pi * r * r * r;
  return v;
}

FractionCensus fraction_census(const ParticleSet& particles) {
  FractionCensus c;
  // One sum per fraction: equal terms add up with the least rounding.
  double fine_volume = 0.0, coarse_volume = 0.0;
  for (std::size_t p = 0; p < particles.size(); ++p) {
    const double r = particles.radius[p];
    const double v = 4.0 / 3.0 * std::numbers::pi * r * r * r;
    if (particles.fraction[p] == Fraction::fine) {
      ++c.fine;
      fine_volume += v;
    } else {
      ++c.coarse;
      coarse_volume += v;
    }
  }
  const double total = fine_volume + coarse_volume;
  c.fines_content = total > 0 ? fine_volume / total : 0.0;
  return c;
}

double void_ratio(const System& system) {
  const double vs = solid_volume(system.particles());
  return (system.walls().volume() - vs) / vs;
}

}  // namespace triax::dem
