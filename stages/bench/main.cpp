// triax-bench: particle-steps per second of the engine on a dense confined
// packing. Packs (untimed), then times only the stepping.
#include <sys/resource.h>

#include <CLI/CLI.hpp>

#include "common/stage_cli.hpp"
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <sstream>

#include "dem/input_error.hpp"
#include "dem/measurements.hpp"
#include "io/content_hash.hpp"
#include "io/engine_config.hpp"
#include "io/program.hpp"
#include "io/sphere_csv.hpp"
#include "protocols/specimen.hpp"
#include "protocols/throughput_benchmark.hpp"

namespace {

triax::dem::Walls parse_box(const std::string& text) {
  std::stringstream in(text);
  std::array<double, 6> v{};
  char comma = ',';
  for (int k = 0; k < 6; ++k)
    if (!(in >> v[k]) || (k < 5 && !(in >> comma && comma == ',')))
      throw triax::InputError("--box = '" + text + "' must be six numbers xmin,xmax,ymin,ymax,zmin,zmax (m)");
  triax::dem::Walls walls;
  for (int w = 0; w < 6; ++w) walls.position[w] = v[w];
  return walls;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"triax-bench: throughput of the DEM engine on a dense packing at 100 kPa"};
  std::string case_name = "mono";
  std::int64_t particles = 10000;
  std::uint64_t steps = 3000, seed = 1;
  int threads = 0;
  double pressure_kpa = 100.0;
  std::optional<std::string> config_path, import_csv, export_csv, box;
  std::vector<std::string> sets;
  app.add_option("--case", case_name, "mono (equal spheres) or binary (size ratio 4, 20 % fines)")
      ->check(CLI::IsMember({"mono", "binary"}));
  app.add_option("--particles", particles, "about this many particles")->check(CLI::Range(2, 100000000));
  app.add_option("--steps", steps, "timed steps")->check(CLI::Range(1, 1000000000));
  app.add_option("--threads", threads, "OpenMP threads, 0 = all cores")->check(CLI::Range(0, 4096));
  app.add_option("--pressure-kpa", pressure_kpa, "packing and holding pressure, kPa")->check(CLI::Range(0.001, 1e6));
  app.add_option("--seed", seed, "placement seed");
  app.add_option("--import-csv", import_csv, "step these spheres (columns x,y,z,r in m) instead of packing");
  app.add_option("--box", box, "with --import-csv: wall planes xmin,xmax,ymin,ymax,zmin,zmax in m");
  app.add_option("--export-csv", export_csv, "write the packed spheres (to reuse, or to feed other codes)");
  bool keep_file_order = false;
  app.add_flag("--keep-file-order", keep_file_order,
               "with --import-csv: step the spheres in the file's order, not renumbered along a Z-order curve as "
               "triax-pack does (to measure what the order costs)");
  app.add_option("--config", config_path, "YAML configuration (material.*, numerics.*)");
  app.add_option("--set", sets, "KEY=VALUE override, repeatable");
  return triax::stage::parse_and_run(app, argc, argv, [&] { return triax::io::run_program("triax-bench", [&] {
    using namespace triax;
    const int used = io::use_threads(threads);
    io::Config config = io::load_config(config_path, sets);
    const dem::Material material = io::read_material(config);
    const dem::Numerics numerics = io::read_numerics(config);
    config.require_all_used();
    const double pressure = pressure_kpa * io::pa_per_kpa;

    dem::ParticleSet ps;
    dem::Walls walls;
    if (import_csv) {
      if (!box) throw InputError("--import-csv needs --box xmin,xmax,ymin,ymax,zmin,zmax");
      ps = io::read_sphere_csv(*import_csv);
      walls = parse_box(*box);
      if (!keep_file_order && ps.size() > 0) {
        const double r_max = *std::max_element(ps.radius.begin(), ps.radius.end());
        ps = protocols::reordered(ps, protocols::spatial_order(ps, 2 * r_max, /*ties_by_position=*/true));
      }
    } else {
      const auto packed = protocols::pack_benchmark_case(
          case_name, particles, pressure, material, numerics, seed,
          [](std::uint64_t s, double ubf, double stress) {
            std::fprintf(stderr, "packing: step %llu, unbalanced ratio %.2e, wall stress %.1f kPa\n",
                         static_cast<unsigned long long>(s), ubf, stress / 1e3);
          });
      if (!packed.converged) std::cerr << "triax-bench: warning: packing did not reach equilibrium\n";
      std::cout << "packing_steps: " << packed.packing_steps << "\n";
      ps = packed.particles;
      walls = packed.walls;
    }
    if (export_csv) io::write_sphere_csv(*export_csv, ps);
    dem::System system(ps, walls, material, numerics);
    std::printf("box: %.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", walls.position[0], walls.position[1],
                walls.position[2], walls.position[3], walls.position[4], walls.position[5]);
    const auto r = protocols::time_stepping(system, steps, pressure);

    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    std::printf("case: %s\nparticles: %llu\nthreads: %d\nsteps: %llu\ntimestep_s: %.6e\n",
                import_csv ? "import" : case_name.c_str(), static_cast<unsigned long long>(r.particles), used,
                static_cast<unsigned long long>(r.steps), r.timestep);
    std::printf("cpu_seconds: %.4f\nparticle_steps_per_cpu_second: %.6e\n", r.cpu_seconds,
                static_cast<double>(r.particles) * static_cast<double>(r.steps) / r.cpu_seconds);
    std::printf("seconds: %.4f\ncontacts_per_particle: %.3f\ncandidate_pairs_per_particle: %.3f\n", r.seconds,
                r.contacts_per_particle, r.candidates_per_particle);
    std::printf("neighbour_rebuilds: %llu\nrebuild_us_per_particle: %.4f\ncoarse_grid_rebuild_us_per_particle: %.4f\n",
                static_cast<unsigned long long>(r.neighbour_rebuilds), r.rebuild_seconds_per_particle * 1e6,
                r.coarse_grid_rebuild_seconds_per_particle * 1e6);
    std::printf("mean_wall_stress_kpa: %.3f\nunbalanced_force_ratio: %.3e\n",
                dem::wall_invariants(system.walls()).p / 1e3, dem::unbalanced_force_ratio(system));
    std::printf("peak_memory_mib: %.1f\nstate_hash: %s\nparticle_steps_per_second: %.6e\n",
                static_cast<double>(usage.ru_maxrss) / 1024.0,
                io::hex(io::motion_state_hash(system.particles())).c_str(), r.particle_steps_per_second);
    return 0;
  }); });
}
