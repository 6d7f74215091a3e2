#pragma once
// triax-micro: the micro-mechanics of specimen states (PHYSICS.md,
// Measurements and Sub-networks; study Figs. 5-9, 14, 15): coordination
// of every particle and its distribution, rattlers, global and skeleton
// void ratios, mechanical coordination, and the stress tensors of the
// whole specimen (ball-wall contacts included), of the ball-ball network,
// and of the CC, CF, FF and wall sub-networks, with eta^k in both forms.
//
// Input (--in, one or more files, each analysed whole):
//   - a state file (pack): the state at "/";
//   - a consolidation artifact: every /states/<Pa>;
//   - a shear artifact: every /states/axial_strain_<e> and /states/peak.
// States of one input are taken by confining pressure, then axial strain.
//
// Keys: micro.rattler_min_contacts (4: the study's CN < 4; 2 gives the
// CN <= 1 alternative it mentions), micro.rattler_iterative (false: one
// pass, as the study; true: peel until every particle left has enough
// contacts with particles left and walls).
//
// Output (--out), an HDF5 artifact:
//   /states/<k>/<name>      one group per analysed state: k the input's
//                           position on the command line (0, 1, ...),
//                           name the state's group there ("root" for "/")
//     particles/position float64 [N,3] m, radius [N] m, fraction uint8 [N]
//                           (copied, so that the file opens in ParaView)
//     particles/coordination int32 [N]  contacts with positive overlap,
//                           walls included
//     particles/rattler uint8 [N]       1 = rattler by the rule
//     coordination_histogram   table: coordination, coarse, fine, all
//                           (particle counts)
//     stress/total, stress/ball_ball, stress/ball_wall  float64 [3,3] Pa
//                           (Love-Weber, compression positive)
//     subnetworks/{cc,cf,ff,walls}/stress  float64 [3,3] Pa; attributes
//                           stress_ratio (axial-deviator q^k / p),
//                           stress_ratio_von_mises (sqrt(3/2 s:s) / p),
//                           contacts; p is the whole specimen's (contacts)
//     contacts/pairs int32 [M,2]        the touching ball-ball contacts
//                           (positive overlap, dem/contact_visitors.hpp's
//                           for_each_touching_pair, in its order):
//                           particle indices i < j
//     contacts/normal_force float64 [M] N  kn delta, compression positive
//     contacts/force float64 [M,3] N    the total contact force on j
//                           (kn delta n + the stored shear force, n the unit
//                           branch from i to j: dem::contact_force)
//     contacts/kind uint8 [M]           0 CC, 1 CF, 2 FF (string array
//                           attribute kinds = cc, cf, ff)
//     attributes: the columns of /summary below, and source_group
//   /summary                table, one row per analysed state, in the
//                           order of the groups (string attribute "groups"
//                           on it lists them): input, confining_pressure
//                           (Pa), axial_strain (nan outside a shear),
//                           is_peak, particles, coarse_count, fine_count,
//                           fines_content, void_ratio, skeleton_void_ratio,
//                           mean_coordination, mechanical_coordination,
//                           rattler_fraction, rattler_fraction_coarse,
//                           rattler_fraction_fines, p, q, stress_ratio (the
//                           walls'), p_contacts, q_contacts,
//                           stress_ratio_contacts, p_ball_ball,
//                           stress_ratio_ball_ball, stress_ratio_{cc,cf,ff,
//                           walls} (axial: the four sum to
//                           stress_ratio_contacts), stress_ratio_{cc,cf,ff,
//                           walls}_von_mises, contacts_{cc,cf,ff,walls}
//   root attributes: provenance, stage "micro", rattler_min_contacts,
//     rattler_iterative
// Beside it (OUT with ".h5" replaced): OUT.summary.csv (/summary with a
// first column `group`), OUT.coordination.csv (group, coordination,
// coarse, fine, all, share_coarse, share_fine, share_all: the study's
// Fig. 6), OUT.xdmf for ParaView (io/xdmf.hpp), per analysed state two
// grids on the particle centres: "<k>/<name>", a point cloud with radius,
// fraction, coordination and rattler (apply a Glyph filter scaled by
// radius), and "<k>/<name> force chains", the contacts as line segments
// with normal_force, force (vector) and kind per segment (apply a Tube
// filter scaled by normal_force, or colour the lines by it); a state
// without contacts has no force-chain grid.
//
// Exit status: 0 done; 2 bad input (unknown key, a value out of range, a
// file that holds no state); 1 anything else. A failed run never touches
// an existing OUT.
#include "stage/stage_options.hpp"

namespace triax::stage {

int run_micro_stage(const StageOptions& options);

}  // namespace triax::stage
