// The same inputs give the same bits: for any thread count, and for a state
// copied out and stepped on in a new System (a restart).
#include <gtest/gtest.h>
#include <omp.h>

#include <cstring>
#include <random>

#include "test_systems.hpp"

namespace triax::dem {
namespace {

// 2744 spheres of two sizes on a jittered lattice with random velocities,
// squeezed by six servo walls: contacts form and break, lists get rebuilt.
SystemState squeezed_gas() {
  const double r = testing::kCoarseRadius;
  std::mt19937_64 rng(11);
  ParticleSet ps;
  const int n = 14;
  const double spacing = 2.05 * r;
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        const bool fine = (x + y + z) % 3 == 0;
        ps.add(Vec3(x, y, z) * spacing + Vec3::Constant(r), fine ? 0.25 * r : r,
               fine ? Fraction::fine : Fraction::coarse);
        ps.velocity.back() =
            Vec3(testing::uniform(rng) - 0.5, testing::uniform(rng) - 0.5, testing::uniform(rng) - 0.5) * 2.0;
      }
  Walls walls = make_box_walls(Vec3::Constant(-0.02 * r), Vec3::Constant((n - 1) * spacing + 2.02 * r));
  for (auto& c : walls.control) c = WallControl{true, 100e3, 0.5, 1.0};
  System system(ps, walls, Material{}, Numerics{});
  return system.state();
}

std::vector<char> bytes(const System& s) {
  std::vector<char> out;
  auto append = [&](const void* p, std::size_t n) {
    out.insert(out.end(), static_cast<const char*>(p), static_cast<const char*>(p) + n);
  };
  const ParticleSet& ps = s.particles();
  append(ps.position.data(), ps.size() * sizeof(Vec3));
  append(ps.velocity.data(), ps.size() * sizeof(Vec3));
  append(ps.angular_velocity.data(), ps.size() * sizeof(Vec3));
  append(s.walls().position.data(), sizeof(s.walls().position));
  // The history of live contacts (the candidate list itself depends on when
  // it was last rebuilt, which is not physics).
  const SystemState state = s.state();
  append(state.history_pairs.data(), state.history_pairs.size() * sizeof(Pair));
  append(state.history_shear_force.data(), state.history_shear_force.size() * sizeof(Vec3));
  return out;
}

std::vector<char> run_with_threads(int threads, int steps) {
  omp_set_num_threads(threads);
  System s(squeezed_gas());
  s.run(steps);
  omp_set_num_threads(1);
  EXPECT_GT(s.neighbour_rebuilds(), 2u);
  return bytes(s);
}

TEST(Determinism, OneTwoThreeAndEightThreadsGiveIdenticalBytes) {
  const ScopedParallelMinimum threaded(1024);  // 2744 particles: threaded
  // Eight threads on this machine's cores: more shares of the particles
  // than cores, some of them small.
  const auto one = run_with_threads(1, 1000);
  EXPECT_EQ(one, run_with_threads(2, 1000));
  EXPECT_EQ(one, run_with_threads(3, 1000));
  EXPECT_EQ(one, run_with_threads(8, 1000));
}

// What a protocol changes between steps (friction, from a pack's 0 to a
// shear's 0.5; the velocities) reaches every thread's copies of the
// particles (the ghosts, system.hpp).
std::vector<char> changed_between_steps(int threads) {
  omp_set_num_threads(threads);
  System s(squeezed_gas());
  s.set_friction(0.0);
  s.run(300);
  s.set_friction(0.5);
  s.run(200);
  s.stop_motion();
  s.run(200);
  omp_set_num_threads(1);
  return bytes(s);
}

TEST(Determinism, ChangesBetweenStepsReachEveryThread) {
  const ScopedParallelMinimum threaded(1024);
  const auto one = changed_between_steps(1);
  EXPECT_EQ(one, changed_between_steps(2));
  EXPECT_EQ(one, changed_between_steps(3));
}

TEST(Determinism, RestartedStateContinuesBitwise) {
  System uninterrupted(squeezed_gas());
  uninterrupted.run(1000);

  System first_half(squeezed_gas());
  first_half.run(500);
  System resumed(first_half.state());  // fresh neighbour list, history carried
  resumed.run(500);

  EXPECT_EQ(resumed.step_count(), uninterrupted.step_count());
  EXPECT_EQ(resumed.time(), uninterrupted.time());
  EXPECT_EQ(bytes(resumed), bytes(uninterrupted));
  // Sliding friction was active, so the history carried real information.
  std::size_t loaded = 0;
  for (const Vec3& f : uninterrupted.contacts().shear_force) loaded += f != Vec3::Zero();
  EXPECT_GT(loaded, 20u);
}

}  // namespace
}  // namespace triax::dem
