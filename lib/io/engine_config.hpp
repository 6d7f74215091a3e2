#pragma once
// The engine's parameters read from a Config. Config keys carry their unit
// in the name (kPa, MPa, mm); the engine works in SI, and this is the one
// place where the one becomes the other.
#include "dem/material.hpp"
#include "io/config.hpp"
#include "io/units.hpp"

namespace triax::io {

// The unit factors (pa_per_kpa, ...) are io/units.hpp's.
// material.density_kg_m3 (2530, (0, inf)), material.stiffness_mpa (400,
// (0, inf)), material.wall_stiffness_n_m (1e7, (0, inf)), material.friction
// (0.5, [0, inf)), material.damping (0.7, [0, 1)),
// material.stiffness_reading (ball_property or contact_property).
dem::Material read_material(Config& config);

// numerics.timestep_safety (0.2, (0, 1]), numerics.density_scale (1,
// [1, inf)), numerics.neighbour_skin (0.2, (0, 2]), numerics.particle_order
// (z_curve or slabs: how specimens are numbered, dem/space_order.hpp).
dem::Numerics read_numerics(Config& config);

}  // namespace triax::io
