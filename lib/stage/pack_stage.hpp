#pragma once
// triax-pack: build a binary specimen (or import one from a sphere CSV) and
// pack it isotropically to pack.pressure_kpa (lib/protocols/pack_protocol.hpp
// documents the config keys).
//
// Exit status (through run_program): 0 packed and written; 2 bad input
// (unknown key, value out of range, overlapping imported spheres, a
// checkpoint of another run on --resume); 1 any other failure, among them
// no equilibrium within pack.max_steps; 3 stopped by SIGINT/SIGTERM (or
// request_stop()): OUT.checkpoint.h5 holds the state, rerun with
// --resume to continue. Only exit 0 writes OUT; an existing OUT survives
// every other outcome untouched.
//
// Artifact OUT (HDF5): the specimen state at "/" (io/state_file.hpp layout,
// stage "pack", friction = pack.friction, confining_pressure = the packing
// pressure in Pa, velocities as they are at the end), the provenance
// attributes, and root attributes
//   void_ratio (1), fines_content (1, from the particles: exact to the
//   particle), fines_content_target (1, random placement only),
//   coarse_count, fine_count (int64), cell_size_over_d_max (1, cube root of
//   the box volume / largest diameter), unbalanced_ratio (1),
//   mean_wall_stress (Pa, mean of the six walls), wall_stress_error (1, the
//   worst wall's |s_w / target - 1|), mean_coordination (1, walls
//   included), pack_steps (int64), timestep (s), density_scale (1),
//   specimen_source ("random" or "import").
// Beside it: OUT.run.yaml (run facts, not hashed) and OUT.xdmf, the state
// for ParaView (io/state_xdmf.hpp: grid "root", the particles with radius,
// fraction and velocity; grid "root contacts", /contacts/pairs as line
// segments with shear_force; normal forces are in triax-micro's XDMF, a
// state stores overlaps, not forces). Not hashed: the bytes of OUT do not
// depend on it.
#include "stage/stage_options.hpp"

namespace triax::stage {

int run_pack_stage(const StageOptions& options);

}  // namespace triax::stage
