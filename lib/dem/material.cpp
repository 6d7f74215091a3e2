#include "dem/material.hpp"

#include <cmath>
#include <sstream>

#include "core/input_error.hpp"

namespace triax::dem {
namespace {

// One message shape for every refused parameter: quantity, value, range.
void require(bool ok, const char* quantity, double value, const char* range) {
  if (ok) return;
  std::ostringstream message;
  message << quantity << " = " << value << " is outside the allowed range " << range;
  throw InputError(message.str());
}

}  // namespace

const char* stiffness_reading_name(StiffnessReading reading) {
  return reading == StiffnessReading::contact_property ? "contact_property" : "ball_property";
}

std::optional<StiffnessReading> stiffness_reading_named(const std::string& name) {
  for (const auto reading : {StiffnessReading::ball_property, StiffnessReading::contact_property})
    if (name == stiffness_reading_name(reading)) return reading;
  return std::nullopt;
}

const char* particle_order_name(ParticleOrder order) { return order == ParticleOrder::slabs ? "slabs" : "z_curve"; }

std::optional<ParticleOrder> particle_order_named(const std::string& name) {
  for (const auto order : {ParticleOrder::z_curve, ParticleOrder::slabs})
    if (name == particle_order_name(order)) return order;
  return std::nullopt;
}

void validate(const Material& m) {
  require(std::isfinite(m.density) && m.density > 0, "material density (kg/m^3)", m.density, "(0, inf)");
  require(std::isfinite(m.stiffness_per_radius) && m.stiffness_per_radius > 0,
          "particle stiffness k0 (Pa)", m.stiffness_per_radius, "(0, inf)");
  require(std::isfinite(m.wall_stiffness) && m.wall_stiffness > 0, "wall stiffness (N/m)",
          m.wall_stiffness, "(0, inf)");
  require(std::isfinite(m.friction) && m.friction >= 0, "friction coefficient", m.friction, "[0, inf)");
  require(m.damping >= 0 && m.damping < 1, "local damping coefficient", m.damping, "[0, 1)");
}

void validate(const Numerics& n) {
  // Above 1 the step exceeds sqrt(m_min/k_max); a dense packing, where a
  // particle has several stiff contacts at once, is already unstable there.
  require(n.timestep_safety > 0 && n.timestep_safety <= 1, "time step safety factor",
          n.timestep_safety, "(0, 1]");
  require(std::isfinite(n.density_scale) && n.density_scale >= 1, "density scaling factor",
          n.density_scale, "[1, inf)");
  require(n.neighbour_skin > 0 && n.neighbour_skin <= 2, "neighbour skin (fraction of the smallest radius)",
          n.neighbour_skin, "(0, 2]");
}

}  // namespace triax::dem
