#include "io/engine_config.hpp"

#include <limits>

namespace triax::io {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
// The ranges of dem::validate(), so that a bad value is refused here, where
// the file and key are known.
constexpr Range positive{0, inf, false, false};
constexpr Range non_negative{0, inf, true, false};

}  // namespace

dem::Material read_material(Config& config) {
  const dem::Material defaults;  // the study's values live in one place
  dem::Material m;
  m.density = config.get_double("material.density_kg_m3", defaults.density, positive);
  m.stiffness_per_radius =
      pa_per_mpa * config.get_double("material.stiffness_mpa", defaults.stiffness_per_radius / pa_per_mpa, positive);
  m.wall_stiffness = config.get_double("material.wall_stiffness_n_m", defaults.wall_stiffness, positive);
  m.friction = config.get_double("material.friction", defaults.friction, non_negative);
  m.damping = config.get_double("material.damping", defaults.damping, Range{0, 1, true, false});
  // Added after artifacts existed: its default is not recorded, so that
  // those keep their names (Config::get_choice).
  using dem::StiffnessReading;
  const std::string reading = config.get_choice(
      "material.stiffness_reading",
      {dem::stiffness_reading_name(StiffnessReading::ball_property),
       dem::stiffness_reading_name(StiffnessReading::contact_property)},
      /*omit_default=*/true);
  m.stiffness_reading = *dem::stiffness_reading_named(reading);
  // Only an overflow in the unit conversion can still fail here.
  dem::validate(m);
  return m;
}

dem::Numerics read_numerics(Config& config) {
  const dem::Numerics defaults;
  dem::Numerics n;
  n.timestep_safety = config.get_double("numerics.timestep_safety", defaults.timestep_safety, Range{0, 1, false, true});
  n.density_scale = config.get_double("numerics.density_scale", defaults.density_scale, Range{1, inf, true, false});
  n.neighbour_skin = config.get_double("numerics.neighbour_skin", defaults.neighbour_skin, Range{0, 2, false, true});
  // Added after artifacts existed: its default is not recorded.
  using dem::ParticleOrder;
  n.particle_order = *dem::particle_order_named(config.get_choice(
      "numerics.particle_order",
      {dem::particle_order_name(ParticleOrder::z_curve), dem::particle_order_name(ParticleOrder::slabs)},
      /*omit_default=*/true));
  dem::validate(n);
  return n;
}

}  // namespace triax::io
