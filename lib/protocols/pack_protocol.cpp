#include "protocols/pack_protocol.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "core/input_error.hpp"
#include "dem/measurements.hpp"
#include "dem/neighbour_search.hpp"

namespace triax::protocols {
namespace {

constexpr const char* kProtocolName = "pack";
constexpr const char* kConvergenceTable = "convergence";

dem::SystemState with_friction(dem::SystemState state, double friction) {
  state.material.friction = friction;
  return state;
}

std::uint64_t checkpoint_steps(const ProtocolCheckpoint& c, const PackSettings& settings) {
  if (c.protocol != kProtocolName)
    throw InputError("pack checkpoint: made by protocol '" + c.protocol + "', not 'pack'");
  // The settings decide every step; a checkpoint of other settings would
  // silently give another result.
  if (c.scalar("target_stress") != settings.pressure ||
      c.scalar("check_interval") != static_cast<double>(settings.check_interval) ||
      c.scalar("precompression_factor") != settings.precompression_factor ||
      c.scalar("settle_window") != static_cast<double>(settings.settle_window) ||
      c.scalar("settle_void_ratio_change") != settings.settle_void_ratio_change)
    throw InputError(
        "pack checkpoint: made with another pressure, precompression, check interval or settled-void-ratio rule");
  const double steps = c.scalar("steps");
  if (!(steps >= 0) || steps != std::floor(steps) || steps > 9007199254740992.0)
    throw InputError("pack checkpoint: steps is not a non-negative integer");
  return static_cast<std::uint64_t>(steps);
}

const ProtocolCheckpoint& validated(const ProtocolCheckpoint& c, const PackSettings& settings) {
  checkpoint_steps(c, settings);
  return c;
}

// The recorded checks of one stage, from the checkpoint's convergence table.
std::vector<CompressionProgress> stage_history(const ProtocolCheckpoint& c, int stage) {
  const auto it = c.tables.find(kConvergenceTable);
  if (it == c.tables.end()) throw InputError("pack checkpoint: the convergence table is missing");
  std::vector<CompressionProgress> out;
  for (const std::vector<double>& row : it->second.rows) {
    if (row.size() != 6) throw InputError("pack checkpoint: a convergence row has not 6 columns");
    if (row[1] != stage) continue;
    CompressionProgress p;
    p.steps = static_cast<std::uint64_t>(row[0]);
    p.unbalanced_ratio = row[2];
    p.void_ratio = row[3];
    p.mean_stress = row[4];
    p.worst_wall_error = row[5];
    out.push_back(p);
  }
  return out;
}

void append_rows(Table& table, const std::vector<CompressionProgress>& history, int stage) {
  for (const CompressionProgress& p : history)
    table.rows.push_back({static_cast<double>(p.steps), static_cast<double>(stage), p.unbalanced_ratio, p.void_ratio,
                          p.mean_stress, p.worst_wall_error});
}

}  // namespace

CompressionSettings compression_settings(const PackSettings& s) {
  CompressionSettings c;
  c.target_stress = s.pressure;
  c.stress_tolerance = s.stress_tolerance;
  c.unbalanced_limit = s.unbalanced_ratio_limit;
  c.gain_factor = s.servo_gain;
  c.max_steps = s.max_steps;
  c.check_interval = s.check_interval;
  c.settle_window = s.settle_window;
  c.settle_void_ratio_change = s.settle_void_ratio_change;
  return c;
}

CompressionSettings precompression_settings(const PackSettings& s) {
  CompressionSettings c = compression_settings(s);
  c.target_stress = s.precompression_factor * s.pressure;
  // Measured: a looser first equilibrium (1e-3) leaves the rearranging to
  // the final stage, at the slow pace of the lower pressure (binary, 3400
  // particles: 492k steps in all against 260k). The walls need not be as
  // exact: only the final stage's state is kept.
  c.stress_tolerance = std::max(0.01, s.stress_tolerance);
  return c;
}

dem::Walls bounding_box_walls(const dem::ParticleSet& ps) {
  dem::Vec3 lo = dem::Vec3::Constant(INFINITY), hi = dem::Vec3::Constant(-INFINITY);
  for (std::size_t p = 0; p < ps.size(); ++p) {
    lo = lo.cwiseMin(ps.position[p] - dem::Vec3::Constant(ps.radius[p]));
    hi = hi.cwiseMax(ps.position[p] + dem::Vec3::Constant(ps.radius[p]));
  }
  return dem::make_box_walls(lo, hi);
}

SphereOverlaps find_overlaps(const dem::ParticleSet& ps, double tolerance) {
  SphereOverlaps out;
  if (ps.size() < 2) return out;
  const dem::Walls box = bounding_box_walls(ps);
  dem::Vec3 lo, hi;
  for (int a = 0; a < 3; ++a) {
    lo[a] = box.position[2 * a];
    hi[a] = box.position[2 * a + 1];
  }
  // Skin 0: exactly the pairs that overlap at all.
  for (const dem::Pair& pr : dem::find_pairs(ps.position, ps.radius, lo, hi, 0.0)) {
    const double overlap = ps.radius[pr.i] + ps.radius[pr.j] - (ps.position[pr.j] - ps.position[pr.i]).norm();
    const double relative = overlap / std::min(ps.radius[pr.i], ps.radius[pr.j]);
    if (!(relative > tolerance)) continue;
    ++out.count;
    if (relative > out.worst_relative) {
      out.worst_relative = relative;
      out.worst = pr;
    }
  }
  return out;
}

double max_overlap_over_min_radius(const dem::System& system) {
  const dem::ParticleSet& ps = system.particles();
  if (ps.size() == 0) return 0.0;
  const double r_min = *std::min_element(ps.radius.begin(), ps.radius.end());
  double worst = 0.0;
  // The contact list holds every pair within the skin, so every touching pair.
  for (const dem::Pair& pr : system.contacts().pairs()) {
    const double gap = (ps.position[pr.j] - ps.position[pr.i]).norm();
    worst = std::max(worst, ps.radius[pr.i] + ps.radius[pr.j] - gap);
  }
  const dem::Walls& walls = system.walls();
  for (std::size_t p = 0; p < ps.size(); ++p)
    for (int w = 0; w < dem::kWallCount; ++w)
      worst = std::max(worst, dem::wall_overlap(w, walls.position[w], ps.position[p], ps.radius[p]));
  return worst / r_min;
}

PackProtocol::PackProtocol(const dem::SystemState& initial, const PackSettings& settings)
    : settings_(settings),
      system_(std::make_unique<dem::System>(with_friction(initial, settings.friction))),
      stage_(settings.precompression_factor > 1.0 ? 0 : 1),
      compression_(*system_, stage_ == 0 ? precompression_settings(settings) : compression_settings(settings)) {}

PackProtocol::PackProtocol(const ProtocolCheckpoint& checkpoint, const PackSettings& settings)
    : settings_(settings),
      system_(std::make_unique<dem::System>(validated(checkpoint, settings).system)),
      stage_(static_cast<int>(checkpoint.scalar("stage"))),
      precompression_steps_(static_cast<std::uint64_t>(checkpoint.scalar("precompression_steps"))),
      precompression_history_(stage_ == 1 ? stage_history(checkpoint, 0) : std::vector<CompressionProgress>{}),
      compression_(stage_ == 0 ? precompression_settings(settings) : compression_settings(settings),
                   checkpoint_steps(checkpoint, settings), stage_history(checkpoint, stage_)) {
  if (stage_ != 0 && stage_ != 1) throw InputError("pack checkpoint: stage is neither 0 nor 1");
}

void PackProtocol::finish_precompression() {
  precompression_steps_ = compression_.steps();
  precompression_history_ = compression_.history();
  stage_ = 1;
  // The final stage counts on from here, within the same max_steps.
  compression_ = IsotropicCompression(*system_, compression_settings(settings_), precompression_steps_);
}

bool PackProtocol::advance(std::uint64_t steps) {
  const std::uint64_t until = compression_.steps() + steps;
  if (precompressing()) {
    compression_.advance(*system_, steps);
    if (!compression_.converged()) return done();  // not there yet, or out of steps in the first stage
    finish_precompression();
  }
  if (compression_.steps() < until) compression_.advance(*system_, until - compression_.steps());
  return done();
}

double PackProtocol::fraction_done() const {
  // No estimate: the unbalanced ratio of a frictionless pack falls in
  // bursts and plateaus (README, "A pack that converges fast"), so any time
  // left would be wrong by orders of magnitude. The progress text shows
  // the ratio against its limit instead.
  return done() ? 1.0 : std::numeric_limits<double>::quiet_NaN();
}

std::string PackProtocol::progress_text() const {
  const CompressionProgress& p = compression_.last();
  char text[280];
  std::snprintf(text, sizeof text,
                "%sstep %llu, e = %.5f, unbalanced ratio %.2e (limit %.0e), wall stress %.4g kPa (worst %.2f %% off)",
                precompressing() ? "precompression, " : "", static_cast<unsigned long long>(compression_.steps()),
                p.void_ratio, p.unbalanced_ratio, compression_.settings().unbalanced_limit, p.mean_stress / 1e3,
                100.0 * p.worst_wall_error);
  return text;
}

ProtocolCheckpoint PackProtocol::checkpoint() const {
  ProtocolCheckpoint c;
  c.protocol = kProtocolName;
  c.system = system_->state();
  c.scalars["steps"] = static_cast<double>(compression_.steps());
  c.scalars["target_stress"] = settings_.pressure;
  c.scalars["check_interval"] = static_cast<double>(settings_.check_interval);
  c.scalars["precompression_factor"] = settings_.precompression_factor;
  c.scalars["stage"] = stage_;
  c.scalars["precompression_steps"] = static_cast<double>(precompression_steps_);
  c.scalars["settle_window"] = static_cast<double>(settings_.settle_window);
  c.scalars["settle_void_ratio_change"] = settings_.settle_void_ratio_change;
  c.tables[kConvergenceTable] = convergence();
  return c;
}

Table PackProtocol::convergence() const {
  Table t;
  t.columns = {"step", "stage", "unbalanced_ratio", "void_ratio", "mean_wall_stress", "worst_wall_error"};
  t.units = {"1", "1", "1", "1", "Pa", "1"};
  append_rows(t, precompression_history_, 0);
  append_rows(t, compression_.history(), stage_);
  return t;
}

PackSummary PackProtocol::summary() const {
  const dem::System& s = *system_;
  const dem::ParticleSet& ps = s.particles();
  PackSummary out;
  const dem::FractionCensus census = dem::fraction_census(ps);
  out.coarse_count = census.coarse;
  out.fine_count = census.fine;
  out.fines_content = census.fines_content;
  const double r_max = *std::max_element(ps.radius.begin(), ps.radius.end());
  out.void_ratio = dem::void_ratio(s);
  out.cell_size_over_d_max = std::cbrt(s.walls().volume()) / (2.0 * r_max);
  const CompressionProgress e = equilibrium_progress(s, settings_.pressure);
  out.unbalanced_ratio = e.unbalanced_ratio;
  out.mean_wall_stress = e.mean_stress;
  out.worst_wall_error = e.worst_wall_error;
  out.mean_coordination = dem::mean_coordination_number(s);
  out.steps = compression_.steps();
  out.precompression_steps = precompressing() ? compression_.steps() : precompression_steps_;
  out.stopped_by = precompressing() ? StopRule::none : compression_.stopped_by();
  return out;
}

}  // namespace triax::protocols
