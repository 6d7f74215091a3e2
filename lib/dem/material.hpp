#pragma once
// The study's material and numerical parameters (PHYSICS.md), SI units.
// Config keys (INTERFACES.md) map onto these one to one; the defaults are
// the study's values.

#include <optional>
#include <string>

namespace triax::dem {

// Two readings of Table 2's "particle normal stiffness 400 MPa x r"
// (PHYSICS.md); linear_contact.hpp turns either into contact stiffnesses.
enum class StiffnessReading {
  // Each ball carries k_i = k0 r_i (the PFC 4 ball-property style); a
  // contact's springs are in series: ball-ball k_i k_j / (k_i + k_j),
  // ball-wall k_i k_w / (k_i + k_w). The default.
  ball_property,
  // The contact carries k0 r of its own: ball-ball k0 r_ij with the
  // harmonic mean r_ij = 2 r_i r_j / (r_i + r_j) (twice the series value,
  // so k0 r for equal balls), ball-wall k_w itself.
  contact_property,
};

struct Material {
  double density = 2530.0;                 // kg/m^3 (material.density_kg_m3)
  double stiffness_per_radius = 400.0e6;   // k0 in k_i = k0 r_i, N/m per m (material.stiffness_mpa)
  double wall_stiffness = 1.0e7;           // N/m (material.wall_stiffness_n_m)
  double friction = 0.5;                   // particle-particle Coulomb coefficient
  double damping = 0.7;                    // local damping alpha, per degree of freedom
  StiffnessReading stiffness_reading = StiffnessReading::ball_property;  // material.stiffness_reading
};

// How specimens are numbered (space_order.hpp) when placed, imported or
// renumbered. The numbering sets the order of every sum: the two orders
// give different bits.
enum class ParticleOrder {
  // A Z-order (Morton) curve over cells of 2 r_max. The default.
  z_curve,
  // Slabs one cell thick across the longest axis, a 2D Z-order curve within
  // each: a thread's share then ends at about a plane, with half the
  // boundary pairs of a Z-order cut (README, "Two threads").
  slabs,
};

struct Numerics {
  // dt = timestep_safety * sqrt(m_min / k_max) (PHYSICS.md).
  double timestep_safety = 0.2;
  // All masses and inertias are multiplied by this (dt grows by its sqrt).
  double density_scale = 1.0;
  // Verlet skin of the neighbour list, as a fraction of the smallest radius.
  double neighbour_skin = 0.2;
  ParticleOrder particle_order = ParticleOrder::z_curve;  // numerics.particle_order
};

// The reading's name in configs and states: "ball_property" or
// "contact_property"; stiffness_reading_named returns nullopt for others.
const char* stiffness_reading_name(StiffnessReading reading);
std::optional<StiffnessReading> stiffness_reading_named(const std::string& name);

// The order's name in configs and states: "z_curve" or "slabs";
// particle_order_named returns nullopt for others.
const char* particle_order_name(ParticleOrder order);
std::optional<ParticleOrder> particle_order_named(const std::string& name);

// Throw InputError naming the quantity and its allowed range.
void validate(const Material& material);
void validate(const Numerics& numerics);

}  // namespace triax::dem
