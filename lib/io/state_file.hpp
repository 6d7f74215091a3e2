#pragma once
// The specimen state in an artifact (HDF5 file; artifact_file.hpp writes
// and reads the file itself). Stages talk only through these files and
// other tools read them (h5py, ParaView, reviewers' scripts), so the layout
// below is a public interface (INTERFACES.md): keep the names, add beside
// them.
//
// A specimen state is one group G ("/" or e.g. "/states/100000"):
//   G/particles/position          float64 [N,3]  m       centres
//   G/particles/radius            float64 [N]    m
//   G/particles/velocity          float64 [N,3]  m/s     at the half step t - dt/2
//   G/particles/angular_velocity  float64 [N,3]  rad/s   at the half step
//   G/particles/fraction          uint8   [N]    1       0 = coarse, 1 = fine
//   G/particles/id                int64   [N]    1       who each particle is (ParticleSet::id):
//                                                         the engine renumbers for speed, the id stays;
//                                                         absent in older files (read as 0..N-1)
//   G/contacts/pairs              int64   [M,2]  1       i < j, sorted by (i, j)
//   G/contacts/shear_force        float64 [M,3]  N       stored tangential force on j
//   G/walls/position              float64 [6]    m       x-, x+, y-, y+, z-, z+ planes
//   G/walls/stress                float64 [6]    Pa      normal force / current area
//   G/walls/velocity *            float64 [6]    m/s     along +axis
//   G/walls/normal_force *        float64 [6]    N       (the stress before division)
//   G/walls/contact_stiffness *   float64 [6]    N/m     summed normal stiffness
//   G/walls/contact_count *       int32   [6]    1
//   G/walls/servo *               uint8   [6]    1       1 = servo-controlled
//   G/walls/target_stress *       float64 [6]    Pa      servo target
//   G/walls/gain_factor *         float64 [6]    1       servo beta
//   G/walls/max_speed *           float64 [6]    m/s     servo speed cap
// every dataset with a string attribute "units"; attributes of G:
//   stage string, friction (1), confining_pressure (Pa), time * (s),
//   step * (uint64), density * (kg/m^3), stiffness_per_radius * (N/m per m),
//   wall_stiffness * (N/m), damping * (1), timestep_safety * (1),
//   density_scale * (1), neighbour_skin * (fraction of the smallest radius),
//   stiffness_reading * (string; written only when "contact_property"),
//   particle_order * (string; written only when "slabs").
// The starred items are triax's additions. read_state requires the rest
// and defaults a missing starred item (0, servo off, dem::Material and
// dem::Numerics defaults; normal_force = stress * area), so that a state
// written by another tool to the public table can be read.
#include <string>

#include "dem/system.hpp"
#include "io/artifact_file.hpp"

namespace triax::io {

// The layout above at `group` of the writer's file, created with its
// parents if absent. Refuses (std::invalid_argument) what System(state)
// would refuse (e.g. history pairs that are not i < j sorted), so that no
// artifact holds a state that cannot be read back.
void write_state(ArtifactWriter& writer, const std::string& group, const dem::SystemState& state,
                 const std::string& stage, double confining_pressure);

// The state in group `group` of file `path`. Bad input (no such file, not
// HDF5, a missing or ill-shaped dataset, bad pair indices) is an InputError
// naming the file and the object, e.g.
//   "state.h5: /particles/radius is missing: not a specimen state".
dem::SystemState read_state(const std::string& path, const std::string& group = "/");

// The stage label of a state (not part of dem::SystemState).
struct StateLabel {
  std::string stage;
  double confining_pressure = 0.0;  // Pa
};
StateLabel read_state_label(const std::string& path, const std::string& group = "/");

}  // namespace triax::io
