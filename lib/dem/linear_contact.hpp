#pragma once
// The study's "linear model" (PHYSICS.md): normal spring kn delta,
// incremental tangential spring ks du_s rotated into the current tangent
// plane, Coulomb limit mu f_n; no dashpot, no rolling resistance; smooth
// walls (normal spring only). The whole law lives here, its stiffnesses,
// forces and elastic energies, and the step, the measurements and the
// analysis all call it: another law would replace this one file (the wall
// geometry is walls.hpp's).
#include <cmath>

#include "dem/types.hpp"

namespace triax::dem {

// Stiffness of two springs in series (ball-ball k_i with k_j, ball-wall k_i with k_w).
inline double series_stiffness(double a, double b) { return a * b / (a + b); }

// The law's springs, in one place for the step, the measurements and the
// analysis. A ball's stiffness is k_i = k0 r_i (System::stiffness); a
// ball-ball contact's normal stiffness is the series of its two balls'
// (ContactList::normal_stiffness), a ball-wall contact's the series of the
// ball's and the wall's (System::wall_contact_stiffness). The tangential
// stiffness equals the normal one: the study's stiffness ratio of 1.
inline double tangential_stiffness(double kn) { return kn; }
// Normal force of a contact overlapping by `overlap` (> 0), N.
inline double normal_force(double kn, double overlap) { return kn * overlap; }
// Elastic energy in the normal spring, and in a tangential one holding
// `shear_force`, J.
inline double normal_elastic_energy(double kn, double overlap) { return 0.5 * kn * overlap * overlap; }
inline double tangential_elastic_energy(double ks, const Vec3& shear_force) {
  return 0.5 * shear_force.squaredNorm() / ks;
}

struct ContactResult {
  Vec3 force_on_j;   // normal + tangential force exerted by i on j, N
  Vec3 n_cross_fs;   // n x f_s; the torque on particle p is -lever_p (n x f_s)
  double lever_i;    // distance from each centre to the contact point, m
  double lever_j;
};

// Relative motion of the contact point, in one place for the law and its tests:
// velocity of j's material point at the contact minus i's.
inline Vec3 contact_relative_velocity(const Vec3& n, double lever_i, double lever_j, const Vec3& vi,
                                      const Vec3& vj, const Vec3& wi, const Vec3& wj) {
  return (vj - vi) - (lever_j * wj + lever_i * wi).cross(n);
}

// Evaluate one touching contact (branch = x_j - x_i, |branch| < r_i + r_j).
// shear_force is the contact's history: the tangential force on j, updated
// in place. The contact point sits in the middle of the overlap (PFC).
// Always inlined: it is the innermost body of the step loop, and a call
// with eleven arguments costs as much as the law itself.
[[gnu::always_inline]] inline ContactResult linear_contact(const Vec3& branch, double distance, double ri, double rj,
                                    double kn, double ks, double friction, double dt,
                                    const Vec3& vi, const Vec3& vj, const Vec3& wi,
                                    const Vec3& wj, Vec3& shear_force) {
  const Vec3 n = branch * (1.0 / distance);
  const double overlap = ri + rj - distance;
  ContactResult out;
  out.lever_i = ri - 0.5 * overlap;
  out.lever_j = rj - 0.5 * overlap;

  // Carry the stored force into the current tangent plane: the projection
  // is the tilt of the normal to first order, the twist term the pair's
  // mean spin about the normal; the rescale keeps a rigid rotation exactly
  // magnitude-preserving (objectivity).
  Vec3 fs = shear_force;
  const double old_norm2 = fs.squaredNorm();
  if (old_norm2 > 0.0) {
    fs -= fs.dot(n) * n;
    const double twist = 0.5 * dt * (wi + wj).dot(n);
    fs += twist * n.cross(fs);
    const double new_norm2 = fs.squaredNorm();
    if (new_norm2 > 0.0) fs *= std::sqrt(old_norm2 / new_norm2);
  }

  const Vec3 vrel = contact_relative_velocity(n, out.lever_i, out.lever_j, vi, vj, wi, wj);
  const Vec3 vt = vrel - vrel.dot(n) * n;
  fs -= (ks * dt) * vt;

  const double fn = normal_force(kn, overlap);
  const double limit = friction * fn;
  const double fs_norm2 = fs.squaredNorm();
  if (fs_norm2 > limit * limit) fs *= limit / std::sqrt(fs_norm2);

  shear_force = fs;
  out.force_on_j = fn * n + fs;
  out.n_cross_fs = n.cross(fs);
  return out;
}

// The same law at friction 0, where the Coulomb limit zeroes the
// tangential force at every step: only the normal spring is left. It gives
// linear_contact's force bit for bit (up to the sign of a zero component)
// at a third of the cost; the packs, which are frictionless, spend most of
// their time here. The history and the torque terms are zero.
[[gnu::always_inline]] inline Vec3 frictionless_contact_force_on_j(const Vec3& branch, double distance, double ri,
                                                                   double rj, double kn) {
  const Vec3 n = branch * (1.0 / distance);
  const double overlap = ri + rj - distance;
  const double fn = normal_force(kn, overlap);
  return fn * n;
}

}  // namespace triax::dem
