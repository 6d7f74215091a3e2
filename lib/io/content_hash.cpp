#include "io/content_hash.hpp"

#include "core/hash.hpp"

namespace triax::io {

std::uint64_t motion_state_hash(const dem::ParticleSet& ps) {
  const std::size_t bytes = ps.size() * sizeof(dem::Vec3);
  std::uint64_t h = core::hash_bytes(ps.position.data(), bytes);
  h = core::hash_bytes(ps.velocity.data(), bytes, h);
  return core::hash_bytes(ps.angular_velocity.data(), bytes, h);
}

}  // namespace triax::io
