#include "stage/bench_stage.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>
#include <sstream>

#include "core/hash.hpp"
#include "core/input_error.hpp"
#include "dem/space_order.hpp"
#include "io/config.hpp"
#include "io/content_hash.hpp"
#include "io/engine_config.hpp"
#include "io/sphere_csv.hpp"
#include "protocols/shear_protocol.hpp"
#include "protocols/specimen.hpp"
#include "protocols/throughput_benchmark.hpp"
#include "stage/program.hpp"

namespace triax::stage {
namespace {

dem::Walls parse_box(const std::string& text) {
  std::stringstream in(text);
  std::array<double, 6> v{};
  char comma = ',';
  for (int k = 0; k < 6; ++k)
    if (!(in >> v[k]) || (k < 5 && !(in >> comma && comma == ',')))
      throw InputError("--box = '" + text + "' must be six numbers xmin,xmax,ymin,ymax,zmin,zmax (m)");
  dem::Walls walls;
  for (int w = 0; w < 6; ++w) walls.position[w] = v[w];
  return walls;
}

}  // namespace

int run_bench_stage(const BenchOptions& options) {
  const int used = use_threads(options.threads);
  io::Config config = load_config(options.config_path, options.sets);
  const dem::Material material = io::read_material(config);
  const dem::Numerics numerics = io::read_numerics(config);
  config.require_all_used();
  const double pressure = options.pressure_kpa * io::pa_per_kpa;

  const bool pack = options.case_name == "pack", shear = options.case_name == "shear";
  const std::string mixture = pack || shear ? options.mixture : options.case_name;
  const double rate = options.strain_rate_per_s.value_or(
      protocols::scheduled_strain_rate(protocols::kTable4PressuresKpa, protocols::kTable4StrainRates, options.pressure_kpa));
  if (!(rate > 0) || !std::isfinite(rate))
    throw InputError("--strain-rate-per-s = " + std::to_string(rate) + " is outside the allowed range (0, inf)");

  dem::ParticleSet ps;
  dem::Walls walls;
  const auto packing_progress = [](std::uint64_t s, double ubf, double stress) {
    std::fprintf(stderr, "packing: step %llu, unbalanced ratio %.2e, wall stress %.1f kPa\n",
                 static_cast<unsigned long long>(s), ubf, stress / 1e3);
  };
  if (options.import_csv) {
    if (!options.box) throw InputError("--import-csv needs --box xmin,xmax,ymin,ymax,zmin,zmax");
    ps = io::read_sphere_csv(*options.import_csv);
    walls = parse_box(*options.box);
    if (!options.keep_file_order && ps.size() > 0) {
      const double r_max = *std::max_element(ps.radius.begin(), ps.radius.end());
      ps = dem::reordered(ps, dem::spatial_order(ps, 2 * r_max, /*ties_by_position=*/true, numerics.particle_order));
    }
  } else {
    const auto packed =
        pack ? protocols::compress_benchmark_case(mixture, options.particles, pressure, material, numerics,
                                                  options.seed, packing_progress)
             : protocols::pack_benchmark_case(mixture, options.particles, pressure, material, numerics,
                                              options.seed, packing_progress);
    if (!packed.converged)
      std::cerr << "triax-bench: warning: " << (pack ? "the walls did not reach the pressure" : "packing did not reach equilibrium")
                << "\n";
    std::cout << "packing_steps: " << packed.packing_steps << "\n";
    ps = packed.particles;
    walls = packed.walls;
  }
  if (options.export_csv) io::write_sphere_csv(*options.export_csv, ps);
  dem::Material stepped = material;
  if (pack) stepped.friction = 0.0;  // the study packs frictionless
  dem::System system(ps, walls, stepped, numerics);
  std::printf("box: %.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", walls.position[0], walls.position[1], walls.position[2],
              walls.position[3], walls.position[4], walls.position[5]);
  // The start is kept only where it is needed: a copy would count in the
  // peak memory.
  std::optional<dem::SystemState> start;
  if (shear || options.against_independent_copies) start = system.state();
  dem::SystemState end;
  const auto r = shear ? protocols::time_shear(*start, options.steps, pressure, rate, end)
                       : protocols::time_stepping(system, options.steps, pressure);
  if (!shear) end = system.state();

  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);  // before the copies below, which hold a system each
  const double independent =
      options.against_independent_copies
          ? protocols::independent_copies_rate(*start, options.steps, pressure,
                                               shear ? std::optional<double>(rate) : std::nullopt, used)
          : 0.0;
  std::printf("case: %s\n", options.import_csv && !pack && !shear ? "import" : options.case_name.c_str());
  if (options.import_csv)
    std::printf("spheres: %s\n", options.import_csv->c_str());
  else
    std::printf("mixture: %s\n", mixture.c_str());
  if (shear) std::printf("strain_rate_per_s: %.6g\n", rate);
  std::printf("friction: %.6g\nparticles: %llu\nthreads: %d\nsteps: %llu\ntimestep_s: %.6e\n", stepped.friction,
              static_cast<unsigned long long>(r.particles), used, static_cast<unsigned long long>(r.steps), r.timestep);
  std::printf("cpu_seconds: %.4f\nparticle_steps_per_cpu_second: %.6e\n", r.cpu_seconds,
              static_cast<double>(r.particles) * static_cast<double>(r.steps) / r.cpu_seconds);
  std::printf("seconds: %.4f\ncontacts_per_particle: %.3f\ncandidate_pairs_per_particle: %.3f\n", r.seconds,
              r.contacts_per_particle, r.candidates_per_particle);
  std::printf("neighbour_rebuilds: %llu\nrebuild_us_per_particle: %.4f\ncoarse_grid_rebuild_us_per_particle: %.4f\n",
              static_cast<unsigned long long>(r.neighbour_rebuilds), r.rebuild_seconds_per_particle * 1e6,
              r.coarse_grid_rebuild_seconds_per_particle * 1e6);
  std::printf("renumberings: %llu\n", static_cast<unsigned long long>(r.renumberings));
  std::printf("mean_wall_stress_kpa: %.3f\nunbalanced_force_ratio: %.3e\n", r.mean_wall_stress / 1e3,
              r.unbalanced_ratio);
  if (options.against_independent_copies)
    std::printf("independent_copies: %d\nindependent_copies_particle_steps_per_second: %.6e\n"
                "threads_over_independent_copies: %.3f\n",
                used, independent, r.particle_steps_per_second / independent);
  std::printf("peak_memory_mib: %.1f\nstate_hash: %s\nparticle_steps_per_second: %.6e\n",
              static_cast<double>(usage.ru_maxrss) / 1024.0, core::hex(io::motion_state_hash(end.particles)).c_str(),
              r.particle_steps_per_second);
  return 0;
}

}  // namespace triax::stage
