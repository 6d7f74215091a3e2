#include "protocols/throughput_benchmark.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cmath>
#include <exception>

#include "core/input_error.hpp"
#include "dem/measurements.hpp"
#include "protocols/isotropic_compression.hpp"
#include "protocols/shear_protocol.hpp"
#include "protocols/specimen.hpp"

namespace triax::protocols {
namespace {

double process_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

double time_one_search(const dem::System& s, double cell_size) {
  const auto& ps = s.particles();
  dem::Vec3 lo, hi;
  for (int a = 0; a < 3; ++a) {
    lo[a] = s.walls().position[2 * a];
    hi[a] = s.walls().position[2 * a + 1];
  }
  const double r_min = *std::min_element(ps.radius.begin(), ps.radius.end());
  const double skin = s.numerics().neighbour_skin * r_min;
  // One search object and one output, as a System keeps them from one
  // rebuild to the next (the first search also pays for fresh memory).
  dem::NeighbourSearch search;
  std::vector<dem::Pair> pairs;
  double best = INFINITY;
  for (int repeat = 0; repeat < 3; ++repeat) {
    const auto start = std::chrono::steady_clock::now();
    search.find(ps.position, ps.radius, lo, hi, skin, pairs, cell_size);
    best = std::min(best, seconds_since(start));
  }
  return best / static_cast<double>(ps.size());
}

double r_min_of(const dem::System& s) {
  const auto& r = s.particles().radius;
  return *std::min_element(r.begin(), r.end());
}

}  // namespace

namespace {

SpecimenSpec benchmark_mixture(const std::string& mixture, std::int64_t particles, std::uint64_t seed) {
  SpecimenSpec spec;
  spec.seed = seed;
  if (mixture == "mono") {
    spec.fines_content = 0.0;
    spec.coarse_count = particles;
  } else if (mixture == "binary") {
    // f = 0.2 at R = 4: N_f / N_c = f / (1 - f) R^3 = 16.
    spec.fines_content = 0.2;
    spec.size_ratio = 4.0;
    spec.coarse_count = std::max<std::int64_t>(1, std::llround(static_cast<double>(particles) / 17.0));
  } else {
    throw InputError("mixture '" + mixture + "' is not a benchmark mixture; allowed: mono, binary");
  }
  return spec;
}

// The mixture placed at random in its enlarged cell, frictionless as the
// study packs.
dem::System placed_frictionless(const std::string& mixture, std::int64_t particles, std::uint64_t seed,
                                const dem::Material& material, const dem::Numerics& numerics) {
  const PlacedSpecimen placed = place_random(benchmark_mixture(mixture, particles, seed), {}, numerics.particle_order);
  dem::Material frictionless = material;
  frictionless.friction = 0.0;
  return dem::System(placed.particles, placed.walls, frictionless, numerics);
}

PackedCase at_rest(const dem::System& system, std::uint64_t steps, bool converged) {
  PackedCase out{system.particles(), system.walls(), steps, converged};
  for (auto& v : out.particles.velocity) v.setZero();
  for (auto& w : out.particles.angular_velocity) w.setZero();
  return out;
}

}  // namespace

PackedCase pack_benchmark_case(const std::string& mixture, std::int64_t particles, double pressure,
                               const dem::Material& material, const dem::Numerics& numerics,
                               std::uint64_t seed, const PackingProgress& progress) {
  dem::System system = placed_frictionless(mixture, particles, seed, material, numerics);
  CompressionSettings settings;
  settings.target_stress = pressure;
  // A benchmark needs a dense, nearly static packing, not the study's 1e-4:
  // 1e-3 halves the packing time of 10^4 particles and leaves no rebuild
  // in the timed steps.
  settings.unbalanced_limit = 1e-3;
  settings.gain_factor = 0.1;
  settings.max_steps = 400000;
  const CompressionResult r = compress_isotropically(system, settings, [&](const CompressionProgress& p) {
    if (progress) progress(p.steps, p.unbalanced_ratio, p.mean_stress);
  });
  return at_rest(system, r.last.steps, r.converged);
}

PackedCase compress_benchmark_case(const std::string& mixture, std::int64_t particles, double pressure,
                                   const dem::Material& material, const dem::Numerics& numerics,
                                   std::uint64_t seed, const PackingProgress& progress) {
  dem::System system = placed_frictionless(mixture, particles, seed, material, numerics);
  // triax-pack's servo (gain 0.5, speed cap 1e-3 r_min a step).
  for (auto& c : system.walls().control)
    c = dem::WallControl{true, pressure, 0.5, 1e-3 * r_min_of(system) / system.timestep()};
  constexpr std::uint64_t kChunk = 200, kMaxSteps = 2000000;
  std::uint64_t steps = 0;
  double mean = 0.0;
  while (steps < kMaxSteps) {
    system.run(kChunk);
    steps += kChunk;
    mean = 0.0;
    for (int w = 0; w < dem::kWallCount; ++w) mean += system.walls().stress(w) / dem::kWallCount;
    if (progress && steps % 20000 == 0) progress(steps, NAN, mean);
    if (mean >= pressure) break;
  }
  // Keep the velocities: the timed steps continue the compression.
  return PackedCase{system.particles(), system.walls(), steps, mean >= pressure};
}

namespace {

// Times `run` (`steps` steps of a system that has rebuilt its neighbour
// list `rebuilds()` times so far), then measures `system` after it.
ThroughputResult timed(std::uint64_t steps, const std::function<void()>& run, const dem::System& system,
                       const std::function<std::uint64_t()>& rebuilds) {
  ThroughputResult out;
  out.particles = system.particles().size();
  out.steps = steps;
  out.timestep = system.timestep();
  const std::uint64_t rebuilds_before = rebuilds(), renumberings_before = system.renumberings();
  const auto start = std::chrono::steady_clock::now();
  const double cpu_start = process_cpu_seconds();
  run();
  out.seconds = seconds_since(start);
  out.cpu_seconds = process_cpu_seconds() - cpu_start;
  out.particle_steps_per_second = static_cast<double>(out.particles) * static_cast<double>(steps) / out.seconds;
  out.neighbour_rebuilds = rebuilds() - rebuilds_before;
  out.renumberings = system.renumberings() - renumberings_before;
  return out;
}

void measure_contacts(const dem::System& system, ThroughputResult& out) {
  const auto& c = system.contacts();
  std::size_t touching = 0;
  for (auto t : c.touching) touching += t == dem::Touching::yes;
  const double n = static_cast<double>(out.particles);
  out.contacts_per_particle = 2.0 * static_cast<double>(touching) / n;
  out.candidates_per_particle = static_cast<double>(c.size()) / n;
  out.unbalanced_ratio = dem::unbalanced_force_ratio(system);
  out.mean_wall_stress = dem::wall_invariants(system.walls()).p;
  const auto& radius = system.particles().radius;
  const double r_max = *std::max_element(radius.begin(), radius.end());
  const double r_min = r_min_of(system);
  out.rebuild_seconds_per_particle = time_one_search(system, 0.0);
  out.coarse_grid_rebuild_seconds_per_particle =
      time_one_search(system, 2.0 * r_max + system.numerics().neighbour_skin * r_min);
}

void hold_at(dem::System& system, double pressure) {
  for (auto& c : system.walls().control) c = dem::WallControl{true, pressure, 0.5, 1e-3 * r_min_of(system) / system.timestep()};
}

ShearSettings shear_settings(double pressure, double strain_rate) {
  ShearSettings settings;
  settings.confining_pressure = pressure;
  settings.strain_rate = strain_rate;
  return settings;
}

}  // namespace

ThroughputResult time_stepping(dem::System& system, std::uint64_t steps, double pressure) {
  hold_at(system, pressure);
  ThroughputResult out = timed(steps, [&] { system.run(steps); }, system, [&] { return system.neighbour_rebuilds(); });
  measure_contacts(system, out);
  return out;
}

ThroughputResult time_shear(const dem::SystemState& start, std::uint64_t steps, double pressure,
                            double strain_rate, dem::SystemState& end) {
  const ShearSettings settings = shear_settings(pressure, strain_rate);
  ShearProtocol shear(start, settings);
  if (shear.total_steps() < steps)
    throw InputError("--steps = " + std::to_string(steps) + " is more than the shear to " +
                     std::to_string(settings.final_axial_strain) + " axial strain takes (" +
                     std::to_string(shear.total_steps()) + " steps at this rate)");
  ThroughputResult out = timed(steps, [&] { shear.advance(steps); }, shear.system(),
                               [&] { return shear.system().neighbour_rebuilds(); });
  measure_contacts(shear.system(), out);
  end = shear.system().state();
  return out;
}

double independent_copies_rate(const dem::SystemState& start, std::uint64_t steps, double pressure,
                               std::optional<double> shear_strain_rate, int copies) {
  std::exception_ptr failure;
  double seconds = 0.0;
#pragma omp parallel num_threads(copies)
  {
    omp_set_num_threads(1);  // each copy steps on its own thread alone
    std::optional<dem::System> system;
    std::optional<ShearProtocol> shear;
    try {
      if (shear_strain_rate) {
        shear.emplace(start, shear_settings(pressure, *shear_strain_rate));
      } else {
        system.emplace(start);
        hold_at(*system, pressure);
      }
    } catch (...) {
#pragma omp critical
      failure = std::current_exception();
    }
    std::chrono::steady_clock::time_point begin;
#pragma omp barrier
#pragma omp master
    begin = std::chrono::steady_clock::now();
    if (shear) shear->advance(steps);
    if (system) system->run(steps);
#pragma omp barrier
#pragma omp master
    seconds = seconds_since(begin);
  }
  if (failure) std::rethrow_exception(failure);
  return static_cast<double>(copies) * static_cast<double>(start.particles.size()) * static_cast<double>(steps) /
         seconds;
}

}  // namespace triax::protocols
