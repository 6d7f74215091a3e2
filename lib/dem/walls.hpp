#pragma once
// Six rigid, smooth, axis-aligned planar walls bounding a box. Wall w has
// axis w / 2 (0 = x, 1 = y, 2 = z) and side w % 2 (0 = minus, 1 = plus):
// the order x-, x+, y-, y+, z-, z+ of INTERFACES.md.
#include <array>

#include "dem/types.hpp"

namespace triax::dem {

inline constexpr int kWallCount = 6;
inline constexpr int wall_axis(int w) { return w / 2; }
inline constexpr bool wall_is_plus(int w) { return (w % 2) == 1; }
// +1 for a minus wall (its inward normal is +e_axis), -1 for a plus wall.
inline constexpr double wall_inward_sign(int w) { return wall_is_plus(w) ? -1.0 : 1.0; }

// How far a sphere (centre x, radius r) reaches into wall w's plane at
// `plane`: positive when they touch, minus the gap when they do not.
inline double wall_overlap(int w, double plane, const Vec3& x, double r) {
  return r - wall_inward_sign(w) * (x[wall_axis(w)] - plane);
}

// How a wall moves: at a set velocity, or servo-controlled to a normal
// stress with the PFC-style gain of PHYSICS.md.
struct WallControl {
  bool servo = false;
  double target_stress = 0.0;  // Pa, compression positive (servo only)
  double gain_factor = 0.5;    // beta in G = beta A_w / (k_walls dt), 0 < beta <= 1
  double max_speed = 0.0;      // m/s, cap on the servo speed (> 0 when servo)
};

struct Walls {
  std::array<double, kWallCount> position{};  // plane coordinate along its axis, m
  std::array<double, kWallCount> velocity{};  // along +axis, m/s
  std::array<WallControl, kWallCount> control{};

  // Filled by each force evaluation (a measurement, not state):
  std::array<double, kWallCount> normal_force{};  // N, sum of contact normal forces (>= 0)
  std::array<double, kWallCount> contact_stiffness{};  // N/m, summed normal stiffness of its contacts
  std::array<int, kWallCount> contact_count{};

  double length(int axis) const { return position[2 * axis + 1] - position[2 * axis]; }
  double volume() const { return length(0) * length(1) * length(2); }
  // Current area of wall w: the product of the other two box lengths.
  double area(int w) const {
    const int a = wall_axis(w);
    return length((a + 1) % 3) * length((a + 2) % 3);
  }
  double stress(int w) const { return normal_force[w] / area(w); }
  // Mean of the two walls of an axis (PHYSICS.md, Eq. 1).
  double axis_stress(int axis) const { return 0.5 * (stress(2 * axis) + stress(2 * axis + 1)); }
};

// Walls at the planes of a box [lo, hi], at rest, not servo-controlled.
inline Walls make_box_walls(const Vec3& lo, const Vec3& hi) {
  Walls walls;
  for (int a = 0; a < 3; ++a) {
    walls.position[2 * a] = lo[a];
    walls.position[2 * a + 1] = hi[a];
  }
  return walls;
}

}  // namespace triax::dem
