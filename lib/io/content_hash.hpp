#pragma once
// A state's own hash, beside the state (bytes in general: core/hash.hpp).
#include <cstdint>

#include "dem/particles.hpp"

namespace triax::io {

// Over final positions, velocities and angular velocities: equal hashes mean
// bitwise-equal motion states.
std::uint64_t motion_state_hash(const dem::ParticleSet& particles);

}  // namespace triax::io
