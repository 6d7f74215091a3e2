#pragma once
// triax-consolidate: from a packed specimen state (--in) to the
// consolidation path and an equilibrated state at every confining pressure
// (--out). Config keys: protocols/consolidate_protocol.hpp, plus material.*
// and numerics.* (io/engine_config.hpp).
//
// Artifact (--out, HDF5; SI units):
//   /consolidation          table (write_table layout), one row per target
//                           pressure: pressure (Pa), void_ratio,
//                           skeleton_void_ratio, coordination_number,
//                           rattler_fraction_fines,
//                           mechanical_coordination_number,
//                           unbalanced_ratio, steps, mean_wall_stress (Pa)
//   /states/<p>             the equilibrated state at each target, <p> its
//                           pressure as a whole number of Pa (e.g.
//                           /states/100000); state_file.hpp layout, stage
//                           "consolidate", confining_pressure = the target
//   root attributes         provenance (program, program_version,
//                           parameters, inputs), fines_content (V_fines /
//                           V_total of the input), friction (restored),
//                           timestep (s), density_scale (1)
// Beside it: OUT.run.yaml (run facts, never hashed), OUT.xdmf (every state
// for ParaView, io/state_xdmf.hpp: grids "<p>", the particles with radius,
// fraction and velocity, and "<p> contacts", the stored contacts as line
// segments with shear_force; normal forces are in triax-micro's XDMF;
// never hashed) and, while a run is interrupted, OUT.checkpoint.h5.
//
// The material's stiffnesses and density must be those the input state was
// made with (a changed stiffness would turn the packed overlaps into other
// forces): a mismatch is bad input naming the key. Friction, damping and
// numerics.* are this stage's to choose.
#include "stage/stage_options.hpp"

namespace triax::stage {

// Exit status: 0 done; 2 bad input (run_program maps the InputError);
// 1 no equilibrium at some pressure within consolidate.max_steps_per_pressure
// (std::runtime_error naming the pressure); 3 stopped by SIGINT/SIGTERM
// after writing OUT.checkpoint.h5 (rerun with --resume to continue).
int run_consolidate_stage(const StageOptions& options);

}  // namespace triax::stage
