#include "protocols/isotropic_compression.hpp"

#include <algorithm>
#include <cmath>

#include "dem/measurements.hpp"

namespace triax::protocols {

const char* stop_rule_name(StopRule rule) {
  switch (rule) {
    case StopRule::unbalanced_ratio: return "unbalanced_ratio";
    case StopRule::settled_void_ratio: return "settled_void_ratio";
    case StopRule::none: break;
  }
  return "none";
}

CompressionProgress equilibrium_progress(const dem::System& system, double target_stress) {
  CompressionProgress p;
  p.unbalanced_ratio = dem::unbalanced_force_ratio(system);
  p.void_ratio = dem::void_ratio(system);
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

IsotropicCompression::IsotropicCompression(const CompressionSettings& settings, std::uint64_t steps_taken,
                                           std::vector<CompressionProgress> history)
    : settings_(settings), steps_(steps_taken), history_(std::move(history)) {
  if (!history_.empty()) last_ = history_.back();
}

bool IsotropicCompression::settled() const {
  const std::uint64_t window = settings_.settle_window;
  if (window == 0 || history_.empty() || history_.front().steps + window > last_.steps) return false;
  if (!(last_.unbalanced_ratio < kSettledRatioFactor * settings_.unbalanced_limit)) return false;
  double lo = last_.void_ratio, hi = last_.void_ratio;
  for (auto it = history_.rbegin(); it != history_.rend() && it->steps + window >= last_.steps; ++it) {
    lo = std::min(lo, it->void_ratio);
    hi = std::max(hi, it->void_ratio);
  }
  return hi - lo < settings_.settle_void_ratio_change;
}

bool IsotropicCompression::advance(dem::System& system, std::uint64_t steps) {
  // Checks fall on whole multiples of check_interval from the start, so a
  // resumed compression checks (and stops) at the very same steps.
  const std::uint64_t until = steps_ + steps;
  while (!finished() && steps_ < until) {
    system.run(settings_.check_interval);
    steps_ += settings_.check_interval;
    last_ = equilibrium_progress(system, settings_.target_stress);
    last_.steps = steps_;
    history_.push_back(last_);
    if (!(last_.worst_wall_error < settings_.stress_tolerance)) continue;
    if (last_.unbalanced_ratio < settings_.unbalanced_limit)
      stopped_by_ = StopRule::unbalanced_ratio;
    else if (settled())
      stopped_by_ = StopRule::settled_void_ratio;
    converged_ = stopped_by_ != StopRule::none;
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
