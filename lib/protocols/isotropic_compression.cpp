#include "protocols/isotropic_compression.hpp"

#include <algorithm>
#include <cmath>

#include "dem/measurements.hpp"

namespace triax::protocols {

CompressionProgress equilibrium_progress(const dem::System& system, double target_stress) {
  CompressionProgress p;
  p.unbalanced_ratio = dem::unbalanced_force_ratio(system);
  for (int w = 0; w < dem::kWallCount; ++w) {
    const double s = system.walls().stress(w);
    p.mean_stress += s / dem::kWallCount;
    p.worst_wall_error = std::max(p.worst_wall_error, std::abs(s / target_stress - 1.0));
  }
  return p;
}

IsotropicCompression::IsotropicCompression(dem::System& system, const CompressionSettings& settings,
                                           std::uint64_t steps_taken)
    : settings_(settings), steps_(steps_taken) {
  const auto& radii = system.particles().radius;
  const double r_min = radii.empty() ? 0.0 : *std::min_element(radii.begin(), radii.end());
  const double cap = settings.max_wall_travel_per_step * r_min / system.timestep();
  for (auto& c : system.walls().control) c = dem::WallControl{true, settings.target_stress, settings.gain_factor, cap};
}

IsotropicCompression::IsotropicCompression(const CompressionSettings& settings, std::uint64_t steps_taken)
    : settings_(settings), steps_(steps_taken) {}

bool IsotropicCompression::advance(dem::System& system, std::uint64_t steps) {
  // Checks fall on whole multiples of check_interval from the start, so a
  // resumed compression checks (and stops) at the very same steps.
  const std::uint64_t until = steps_ + steps;
  while (!finished() && steps_ < until) {
    system.run(settings_.check_interval);
    steps_ += settings_.check_interval;
    last_ = equilibrium_progress(system, settings_.target_stress);
    last_.steps = steps_;
    converged_ = last_.unbalanced_ratio < settings_.unbalanced_limit &&
                 last_.worst_wall_error < settings_.stress_tolerance;
  }
  return finished();
}

CompressionResult compress_isotropically(dem::System& system, const CompressionSettings& settings,
                                         const std::function<void(const CompressionProgress&)>& progress) {
  IsotropicCompression compression(system, settings);
  while (!compression.advance(system, settings.check_interval))
    if (progress) progress(compression.last());
  if (progress) progress(compression.last());
  return {compression.converged(), compression.last()};
}

}  // namespace triax::protocols
