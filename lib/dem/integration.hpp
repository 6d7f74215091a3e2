#pragma once
// Local damping and the central-difference update, on flat arrays of
// components (3 per particle, as std::vector<Vec3> lays them out), so that
// the loops run several components per instruction (AVX-512 or AVX2 where the
// processor has it); each component gets the arithmetic the step always
// did, so the bits are the same on any processor.
#include <cstdint>

namespace triax::dem {

// Components [first, last): v += damped(f, v) * scale, then (when x is not
// null) x += v dt. damped(f, v) = f - alpha |f| sign(v) (PHYSICS.md);
// scale is 1/m dt (or 1/I dt for spins), per component.
void damped_update(double* v, double* x, const double* f, const double* scale, double alpha, double dt,
                   std::int64_t first, std::int64_t last);

// damped_update of particles [first, last) (components 3 first to 3 last),
// returning their largest |v|^2 after it (v_x^2 + v_y^2 + v_z^2, in that
// order), read in the same pass.
double damped_update_fastest(double* v, double* x, const double* f, const double* scale, double alpha, double dt,
                             std::int64_t first, std::int64_t last);

}  // namespace triax::dem
