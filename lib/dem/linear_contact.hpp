#pragma once
// The study's "linear model" (PHYSICS.md): normal spring kn delta,
// incremental tangential spring ks du_s rotated into the current tangent
// plane, Coulomb limit mu f_n; no dashpot, no rolling resistance; smooth
// walls (normal spring only). The whole law lives here, its stiffnesses,
// forces and elastic energies, and the step, the measurements and the
// analysis all call it: another law would replace this one file (the wall
// geometry is walls.hpp's).
#include <cmath>

#include "dem/material.hpp"
#include "dem/types.hpp"

namespace triax::dem {

// Stiffness of two springs in series (ball-ball k_i with k_j, ball-wall k_i with k_w).
inline double series_stiffness(double a, double b) { return a * b / (a + b); }

// The law's springs, in one place for the step, the measurements and the
// analysis. A ball's stiffness is k_i = k0 r_i (System::stiffness). How a
// contact's normal stiffness follows from its balls' is the material's
// stiffness reading (material.hpp): a ball-ball contact's is
// ball_ball_stiffness (ContactList::normal_stiffness), a ball-wall one's
// ball_wall_stiffness (System::wall_contact_stiffness). The tangential
// stiffness equals the normal one: the study's stiffness ratio of 1.
inline double ball_ball_stiffness(StiffnessReading reading, double ki, double kj) {
  const double series = series_stiffness(ki, kj);
  // 2 k0 ri rj / (ri + rj) = k0 times the harmonic mean radius.
  return reading == StiffnessReading::contact_property ? 2.0 * series : series;
}
inline double ball_wall_stiffness(StiffnessReading reading, double ki, double wall_stiffness) {
  return reading == StiffnessReading::contact_property ? wall_stiffness : series_stiffness(ki, wall_stiffness);
}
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

// One touching contact, component by component: what the law reads and
// what it writes. Plain doubles, so that a batch of contacts side by side
// is one vector per field (contact_batch.hpp).
struct ContactInput {
  double bx, by, bz;  // branch x_j - x_i, m
  double distance;    // |branch| < ri + rj, m
  double ri, rj;      // radii, m
  double kn, ks;      // normal and tangential stiffness, N/m
  double friction, dt;
  double vix, viy, viz, vjx, vjy, vjz;  // velocities, m/s
  double wix, wiy, wiz, wjx, wjy, wjz;  // angular velocities, rad/s
  double fsx, fsy, fsz;                 // the stored tangential force on j, N
};
struct ContactOutput {
  double fsx, fsy, fsz;  // the new tangential force on j (the history), N
  double fx, fy, fz;     // normal + tangential force exerted by i on j, N
  double cx, cy, cz;     // n x f_s; the torque on particle p is -lever_p (n x f_s)
  double lever_i, lever_j;  // distance from each centre to the contact point, m
};

// The law before the Coulomb limit: the elastic trial of the tangential
// force, and what the limit and the outputs need. The law is this and then
// coulomb_limited (linear_contact_law), split so that a batch in which no
// contact slides can skip the limit's root and division.
struct ContactTrial {
  double fx, fy, fz;        // the trial tangential force on j, N
  double nx, ny, nz;        // unit normal, i to j
  double fn, limit;         // normal force and Coulomb limit mu fn, N
  double fs_norm2;          // |trial|^2, N^2
  double lever_i, lever_j;  // distance from each centre to the contact point, m
};

// The law itself, written out per component. Every operation is the one
// the Eigen expressions of the law made (dot products left to right,
// Eigen's cross product), and the branches are selections, so a vector
// lane computes exactly what a scalar call does: the batched step and the
// scalar law give the same bits. The contact point sits in the middle of
// the overlap (PFC).
[[gnu::always_inline]] inline ContactTrial linear_contact_trial(const ContactInput& c) {
  const double inv = 1.0 / c.distance;
  const double nx = c.bx * inv, ny = c.by * inv, nz = c.bz * inv;
  const double overlap = c.ri + c.rj - c.distance;
  ContactTrial out;
  out.nx = nx, out.ny = ny, out.nz = nz;
  out.lever_i = c.ri - 0.5 * overlap;
  out.lever_j = c.rj - 0.5 * overlap;
  // Carry the stored force into the current tangent plane: the projection
  // is the tilt of the normal to first order, the twist term the pair's
  // mean spin about the normal; the rescale keeps a rigid rotation exactly
  // magnitude-preserving (objectivity). A contact with no history keeps it.
  double fx = c.fsx, fy = c.fsy, fz = c.fsz;
  const double old_norm2 = fx * fx + fy * fy + fz * fz;
  {
    const double along = fx * nx + fy * ny + fz * nz;
    double px = fx - along * nx, py = fy - along * ny, pz = fz - along * nz;
    const double twist = 0.5 * c.dt * ((c.wix + c.wjx) * nx + (c.wiy + c.wjy) * ny + (c.wiz + c.wjz) * nz);
    const double tx = ny * pz - nz * py, ty = nz * px - nx * pz, tz = nx * py - ny * px;
    px = px + twist * tx;
    py = py + twist * ty;
    pz = pz + twist * tz;
    const double new_norm2 = px * px + py * py + pz * pz;
    // Computed whether or not it is used (then it may be NaN), so that the
    // choice is a selection a vector lane can make too.
    const double rescale = std::sqrt(old_norm2 / new_norm2);
    const bool carried = old_norm2 > 0.0, rescaled = new_norm2 > 0.0;
    const double sx = px * rescale, sy = py * rescale, sz = pz * rescale;
    fx = carried ? (rescaled ? sx : px) : fx;
    fy = carried ? (rescaled ? sy : py) : fy;
    fz = carried ? (rescaled ? sz : pz) : fz;
  }

  // Relative velocity of the contact point (contact_relative_velocity) and
  // its tangential part.
  const double ax = out.lever_j * c.wjx + out.lever_i * c.wix;
  const double ay = out.lever_j * c.wjy + out.lever_i * c.wiy;
  const double az = out.lever_j * c.wjz + out.lever_i * c.wiz;
  const double vx = (c.vjx - c.vix) - (ay * nz - az * ny);
  const double vy = (c.vjy - c.viy) - (az * nx - ax * nz);
  const double vz = (c.vjz - c.viz) - (ax * ny - ay * nx);
  const double vn = vx * nx + vy * ny + vz * nz;
  const double ksdt = c.ks * c.dt;
  fx = fx - ksdt * (vx - vn * nx);
  fy = fy - ksdt * (vy - vn * ny);
  fz = fz - ksdt * (vz - vn * nz);

  const double fn = normal_force(c.kn, overlap);
  const double limit = c.friction * fn;
  const double fs_norm2 = fx * fx + fy * fy + fz * fz;
  out.fx = fx, out.fy = fy, out.fz = fz;
  out.fn = fn, out.limit = limit, out.fs_norm2 = fs_norm2;
  return out;
}

// Whether the trial exceeds the Coulomb limit.
[[gnu::always_inline]] inline bool slides(const ContactTrial& t) { return t.fs_norm2 > t.limit * t.limit; }

// The rest of the law: the trial capped at the limit where it slides (when
// MaySlide; without, the trial must not slide), and the outputs.
template <bool MaySlide = true>
[[gnu::always_inline]] inline ContactOutput coulomb_limited(const ContactTrial& t) {
  double fx = t.fx, fy = t.fy, fz = t.fz;
  if constexpr (MaySlide) {
    const bool slide = slides(t);
    const double cap = t.limit / std::sqrt(t.fs_norm2);  // used only when it slides
    const double capped_x = fx * cap, capped_y = fy * cap, capped_z = fz * cap;
    fx = slide ? capped_x : fx;
    fy = slide ? capped_y : fy;
    fz = slide ? capped_z : fz;
  }
  ContactOutput out;
  out.lever_i = t.lever_i;
  out.lever_j = t.lever_j;
  out.fsx = fx;
  out.fsy = fy;
  out.fsz = fz;
  out.fx = t.fn * t.nx + fx;
  out.fy = t.fn * t.ny + fy;
  out.fz = t.fn * t.nz + fz;
  out.cx = t.ny * fz - t.nz * fy;
  out.cy = t.nz * fx - t.nx * fz;
  out.cz = t.nx * fy - t.ny * fx;
  return out;
}

[[gnu::always_inline]] inline ContactOutput linear_contact_law(const ContactInput& c) {
  return coulomb_limited(linear_contact_trial(c));
}

// The law on one contact in vector form: the tests' reference (the step
// runs the same law on batches, contact_batch.hpp).
// branch = x_j - x_i, |branch| < r_i + r_j; shear_force is the contact's
// history: the tangential force on j, updated in place.
[[gnu::always_inline]] inline ContactResult linear_contact(const Vec3& branch, double distance, double ri, double rj,
                                                           double kn, double ks, double friction, double dt,
                                                           const Vec3& vi, const Vec3& vj, const Vec3& wi,
                                                           const Vec3& wj, Vec3& shear_force) {
  const ContactOutput o = linear_contact_law({branch.x(), branch.y(), branch.z(), distance, ri, rj, kn, ks, friction,
                                              dt, vi.x(), vi.y(), vi.z(), vj.x(), vj.y(), vj.z(), wi.x(), wi.y(),
                                              wi.z(), wj.x(), wj.y(), wj.z(), shear_force.x(), shear_force.y(),
                                              shear_force.z()});
  shear_force = Vec3(o.fsx, o.fsy, o.fsz);
  return {Vec3(o.fx, o.fy, o.fz), Vec3(o.cx, o.cy, o.cz), o.lever_i, o.lever_j};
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
