#pragma once
// triax-shear: the drained triaxial compression of one consolidated state
// (PHYSICS.md, Protocol 3; protocols/shear_protocol.hpp for the keys and
// the /history columns).
//
// Input (--in, exactly one file):
//   - a consolidation artifact: states in groups /states/<pressure in Pa>;
//     shear.confining_pressure_kpa picks the one whose confining_pressure
//     attribute matches within 1e-9 relative (it may be left out when the
//     file holds a single state); or
//   - a single state file (the state at "/"); shear.confining_pressure_kpa
//     defaults to its confining_pressure attribute and must match it.
// Output (--out), an HDF5 artifact:
//   /history                  the table of shear_protocol.hpp, one row per
//                             record (every shear.record_interval_strain,
//                             plus the start and the end)
//   /states/axial_strain_<e>  the state at each shear.state_strains value e
//   /states/peak              the state at the record of largest stress_ratio
//     each state group has the state_file.hpp layout (stage "shear") and an
//     attribute axial_strain
//   root attributes: provenance (program, program_version, parameters,
//     inputs), stage "shear", input_group (the input state's group),
//     peak_stress_ratio, peak_axial_strain, confining_pressure (Pa),
//     fines_content (of the particles: V_fines / V_solid), coarse_count,
//     fine_count, strain_rate (1/s), final_axial_strain, timestep (s),
//     critical_timestep (s), density_scale, friction, initial_height (m),
//     axial_wall_speed (m/s, each axial wall), total_steps, record_steps,
//     inertial_number_diameter (m) and inertial_number_density (kg/m^3: the
//     scaled density used for stepping) of Eq. 4, max_inertial_number,
//     servo_gain
// Beside it: OUT.run.yaml (run facts, not hashed), OUT.xdmf (every state
// for ParaView, io/state_xdmf.hpp: grids "axial_strain_<e>" and "peak", the
// particles with radius, fraction and velocity, and "<name> contacts", the
// stored contacts as line segments with shear_force; normal forces are in
// triax-micro's XDMF; not hashed) and, while a run is interrupted,
// OUT.checkpoint.h5 (io/artifact_paths.hpp).
//
// Exit status: 0 done; 2 bad input (unknown key, a value out of range, no
// state at the confining pressure -- the message lists those there are --,
// a file that is not a state, a checkpoint of another run); 3 stopped by
// SIGINT/SIGTERM with the checkpoint written (rerun with --resume);
// 1 anything else. A failed or stopped run never touches an existing OUT.
// A warning goes to stderr when the inertial number exceeds
// shear.max_inertial_number (default 1e-4).
#include "stage/stage_options.hpp"

namespace triax::stage {

// The largest inertial number a shear may reach and still count as
// quasi-static (PHYSICS.md, Scale of the work): shear.max_inertial_number's default.
inline constexpr double kQuasiStaticInertialNumber = 1e-4;

int run_shear_stage(const StageOptions& options);

}  // namespace triax::stage
