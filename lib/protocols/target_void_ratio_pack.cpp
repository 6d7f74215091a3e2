#include "protocols/target_void_ratio_pack.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

namespace triax::protocols {
namespace {

PackSettings with_friction(PackSettings settings, double friction) {
  settings.friction = friction;
  return settings;
}

std::string trial_key(std::size_t k, const char* what) { return "search_trial_" + std::to_string(k) + "_" + what; }

}  // namespace

TargetVoidRatioPack::TargetVoidRatioPack(const dem::SystemState& initial, const PackSettings& settings,
                                         const TargetVoidRatio& target)
    : initial_(initial), settings_(settings), target_(target) {
  start_trial(0.0);  // the densest end first
}

TargetVoidRatioPack::TargetVoidRatioPack(const dem::SystemState& initial, const ProtocolCheckpoint& c,
                                         const PackSettings& settings, const TargetVoidRatio& target)
    : initial_(initial), settings_(settings), target_(target) {
  if (c.scalar("search_target") != target.void_ratio || c.scalar("search_tolerance") != target.tolerance ||
      c.scalar("search_max_friction") != target.max_friction)
    throw InputError("pack checkpoint: made with another pack.target_void_ratio search");
  const auto count = static_cast<std::size_t>(c.scalar("search_trials"));
  for (std::size_t k = 0; k < count; ++k)
    trials_.push_back({c.scalar(trial_key(k, "friction")), c.scalar(trial_key(k, "void_ratio")),
                       static_cast<std::uint64_t>(c.scalar(trial_key(k, "steps"))),
                       c.scalar(trial_key(k, "converged")) != 0});
  low_friction_ = c.scalar("search_low_friction");
  low_void_ratio_ = c.scalar("search_low_void_ratio");
  high_friction_ = c.scalar("search_high_friction");
  high_void_ratio_ = c.scalar("search_high_void_ratio");
  low_halvings_ = static_cast<int>(c.scalar("search_low_halvings"));
  high_halvings_ = static_cast<int>(c.scalar("search_high_halvings"));
  trial_ = std::make_unique<PackProtocol>(c, with_friction(settings_, c.scalar("search_friction")));
}

void TargetVoidRatioPack::start_trial(double friction) {
  trial_ = std::make_unique<PackProtocol>(initial_, with_friction(settings_, friction));
}

bool TargetVoidRatioPack::found() const {
  return finished_ && trials_.back().converged &&
         std::abs(trials_.back().void_ratio - target_.void_ratio) <= target_.tolerance;
}

bool TargetVoidRatioPack::unreachable() const {
  if (!finished_ || trials_.size() < 2 || found() || trial_failed()) return false;
  const double densest = trials_[0].void_ratio, loosest = trials_[1].void_ratio;
  return target_.void_ratio < densest - target_.tolerance || target_.void_ratio > loosest + target_.tolerance;
}

double TargetVoidRatioPack::next_friction() const {
  // Regula falsi on g(mu) = e(mu) - target, g < 0 at the low end.
  double g_low = low_void_ratio_ - target_.void_ratio, g_high = high_void_ratio_ - target_.void_ratio;
  g_low *= std::pow(0.5, low_halvings_);
  g_high *= std::pow(0.5, high_halvings_);
  const double width = high_friction_ - low_friction_;
  double mu = low_friction_ + width * (-g_low) / (g_high - g_low);
  // Never at (or next to) an end: every trial narrows the bracket.
  return std::clamp(mu, low_friction_ + 0.02 * width, high_friction_ - 0.02 * width);
}

void TargetVoidRatioPack::finish_trial() {
  const PackSummary s = trial_->summary();
  const double friction = trial_->settings().friction;
  trials_.push_back({friction, s.void_ratio, s.steps, trial_->converged()});
  const double g = s.void_ratio - target_.void_ratio;
  if (!trial_->converged() || std::abs(g) <= target_.tolerance ||
      static_cast<int>(trials_.size()) >= target_.max_trials) {
    finished_ = true;
    return;
  }
  if (trials_.size() == 1) {  // the densest end: now the loosest
    low_friction_ = friction;
    low_void_ratio_ = s.void_ratio;
    if (g > 0) {  // denser than frictionless asked for
      finished_ = true;
      return;
    }
    start_trial(target_.max_friction);
    return;
  }
  if (trials_.size() == 2) {
    high_friction_ = friction;
    high_void_ratio_ = s.void_ratio;
    if (g < 0) {  // looser than the loosest asked for
      finished_ = true;
      return;
    }
  } else if (g < 0) {
    if (s.void_ratio > low_void_ratio_) {
      low_friction_ = friction;
      low_void_ratio_ = s.void_ratio;
    }
    low_halvings_ = 0;
    ++high_halvings_;  // the high side kept again: halve its weight
  } else {
    if (s.void_ratio < high_void_ratio_) {
      high_friction_ = friction;
      high_void_ratio_ = s.void_ratio;
    }
    high_halvings_ = 0;
    ++low_halvings_;
  }
  start_trial(next_friction());
}

bool TargetVoidRatioPack::advance(std::uint64_t steps) {
  const std::uint64_t until = steps_taken() + steps;
  while (!finished_ && steps_taken() < until) {
    if (trial_->advance(until - steps_taken())) finish_trial();
  }
  return finished_;
}

std::uint64_t TargetVoidRatioPack::steps_taken() const {
  std::uint64_t steps = 0;
  for (const PackTrial& t : trials_) steps += t.steps;
  if (!finished_) steps += trial_->steps_taken();
  return steps;
}

double TargetVoidRatioPack::fraction_done() const {
  return finished_ ? 1.0 : std::numeric_limits<double>::quiet_NaN();  // as each trial's: no honest estimate
}

std::string TargetVoidRatioPack::progress_text() const {
  char text[120];
  std::snprintf(text, sizeof text, "void ratio search, trial %zu (friction %.4g): ", trials_.size() + 1,
                trial_->settings().friction);
  return text + trial_->progress_text();
}

ProtocolCheckpoint TargetVoidRatioPack::checkpoint() const {
  ProtocolCheckpoint c = trial_->checkpoint();
  c.scalars["search_target"] = target_.void_ratio;
  c.scalars["search_tolerance"] = target_.tolerance;
  c.scalars["search_max_friction"] = target_.max_friction;
  c.scalars["search_friction"] = trial_->settings().friction;
  c.scalars["search_trials"] = static_cast<double>(trials_.size());
  for (std::size_t k = 0; k < trials_.size(); ++k) {
    c.scalars[trial_key(k, "friction")] = trials_[k].friction;
    c.scalars[trial_key(k, "void_ratio")] = trials_[k].void_ratio;
    c.scalars[trial_key(k, "steps")] = static_cast<double>(trials_[k].steps);
    c.scalars[trial_key(k, "converged")] = trials_[k].converged ? 1.0 : 0.0;
  }
  c.scalars["search_low_friction"] = low_friction_;
  c.scalars["search_low_void_ratio"] = low_void_ratio_;
  c.scalars["search_high_friction"] = high_friction_;
  c.scalars["search_high_void_ratio"] = high_void_ratio_;
  c.scalars["search_low_halvings"] = low_halvings_;
  c.scalars["search_high_halvings"] = high_halvings_;
  return c;
}

}  // namespace triax::protocols
