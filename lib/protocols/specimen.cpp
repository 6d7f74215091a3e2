#include "protocols/specimen.hpp"

#include <algorithm>
#include <tuple>
#include <array>
#include <functional>
#include <cmath>
#include <numbers>
#include <numeric>
#include <random>
#include <sstream>
#include <unordered_map>

#include "core/input_error.hpp"
#include "dem/space_order.hpp"

namespace triax::protocols {
namespace {

void require(bool ok, const char* key, double value, const char* range) {
  if (ok) return;
  std::ostringstream m;
  m << key << " = " << value << " is outside the allowed range " << range;
  throw InputError(m.str());
}

// Uniform in [0, 1) from 53 random bits: identical on every platform
// (std::uniform_real_distribution is not specified bit for bit).
double uniform(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

// Hash grid of placed spheres for overlap tests, cells sized to the
// largest diameter so that a 3x3x3 block holds every possible overlap.
class PlacementGrid {
 public:
  PlacementGrid(double cell, int cells_per_side) : cell_(cell), n_(cells_per_side) {}
  bool overlaps(const dem::ParticleSet& ps, const dem::Vec3& x, double r) const {
    const auto c = cell_of(x);
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const auto it = members_.find(key(c[0] + dx, c[1] + dy, c[2] + dz));
          if (it == members_.end()) continue;
          for (const std::int32_t p : it->second) {
            const double reach = r + ps.radius[p];
            if ((ps.position[p] - x).squaredNorm() < reach * reach) return true;
          }
        }
    return false;
  }
  void insert(const dem::Vec3& x, std::int32_t p) {
    const auto c = cell_of(x);
    members_[key(c[0], c[1], c[2])].push_back(p);
  }

 private:
  std::array<int, 3> cell_of(const dem::Vec3& x) const {
    return {static_cast<int>(x[0] / cell_), static_cast<int>(x[1] / cell_), static_cast<int>(x[2] / cell_)};
  }
  std::int64_t key(int x, int y, int z) const {
    return (static_cast<std::int64_t>(z + 1) * (n_ + 2) + (y + 1)) * (n_ + 2) + (x + 1);
  }
  double cell_;
  int n_;
  std::unordered_map<std::int64_t, std::vector<std::int32_t>> members_;
};

// f / (1 - f) N_c R^3: the fines whose volume makes the fines content f
// (one size per fraction, or equal spreads).
double nearest_fine_count(double f, double coarse, double size_ratio) {
  return f / (1.0 - f) * coarse * size_ratio * size_ratio * size_ratio;
}

double fines_content_of(std::int64_t coarse, std::int64_t fine, double size_ratio) {
  const double vf = static_cast<double>(fine) / (size_ratio * size_ratio * size_ratio);
  const double vc = static_cast<double>(coarse);
  return vf / (vf + vc);
}

}  // namespace

void validate(const SpecimenSpec& s) {
  require(s.fines_content >= 0 && s.fines_content < 1, "specimen.fines_content", s.fines_content, "[0, 1)");
  require(s.coarse_diameter > 0 && std::isfinite(s.coarse_diameter), "specimen.coarse_diameter_mm",
          s.coarse_diameter * 1e3, "(0, inf)");
  require(s.size_ratio >= 1 && s.size_ratio <= 20, "specimen.size_ratio", s.size_ratio, "[1, 20]");
  require(s.coarse_count >= 1 && s.coarse_count <= 100000000, "specimen.coarse_count",
          static_cast<double>(s.coarse_count), "[1, 1e8]");
  require(s.size_spread >= 0 && s.size_spread < 0.5, "specimen.size_spread", s.size_spread, "[0, 0.5)");
  require(s.placement_solid_fraction > 0 && s.placement_solid_fraction <= 0.35,
          "specimen.placement_solid_fraction", s.placement_solid_fraction, "(0, 0.35]");
  if (s.cell_over_d_max) {
    require(*s.cell_over_d_max >= 2 && *s.cell_over_d_max <= 1000, "specimen.cell_over_d_max", *s.cell_over_d_max,
            "[2, 1000]");
    if (s.fine_count)
      throw InputError("specimen.fine_count and specimen.cell_over_d_max are both given: a cell sized by "
                       "cell_over_d_max takes its fines from specimen.fines_content; remove one of the two");
  }
  if (!s.fine_count) return;
  require(*s.fine_count >= 0 && *s.fine_count <= 2000000000, "specimen.fine_count", static_cast<double>(*s.fine_count),
          "[0, 2e9]");
  if (!s.fines_content_given) return;
  std::ostringstream m;
  m.precision(6);
  if (s.fines_content == 0 && *s.fine_count > 0) {
    m << "specimen.fine_count = " << *s.fine_count << " is given with specimen.fines_content = 0: a specimen "
      << "without fines has specimen.fine_count = 0; remove one of the two";
    throw InputError(m.str());
  }
  // Equal spreads: the mean volumes of both fractions carry the same factor.
  const double nearest = nearest_fine_count(s.fines_content, static_cast<double>(s.coarse_count), s.size_ratio);
  if (std::abs(static_cast<double>(*s.fine_count) - nearest) > 1.0) {
    m << "specimen.fine_count = " << *s.fine_count << " and specimen.fines_content = " << s.fines_content
      << " disagree by more than one fine particle's mass: with specimen.coarse_count = " << s.coarse_count
      << " that fines content is " << nearest << " fines, and " << *s.fine_count << " fines give a fines content of "
      << fines_content_of(s.coarse_count, *s.fine_count, s.size_ratio) << "; give one of the two";
    throw InputError(m.str());
  }
}

double estimated_packed_void_ratio(double f, double cell_over_d_max) {
  // Bulk: Table 3's e0 at f = 0, 5, ..., 30 % less a wall layer of
  // 1 / (L / d_max), linear in between, then towards the fines' own
  // packing at f = 1. Good to a few hundredths, which the 5 % on the
  // cell edge allows many times over.
  static constexpr double kBulk[] = {0.60, 0.51, 0.43, 0.36, 0.31, 0.28, 0.28};
  double bulk;
  if (f >= 0.3) {
    bulk = 0.28 + (0.60 - 0.28) * (f - 0.3) / 0.7;
  } else {
    const double at = std::max(0.0, f) / 0.05;
    const int k = std::min(5, static_cast<int>(at));
    bulk = kBulk[k] + (kBulk[k + 1] - kBulk[k]) * (at - k);
  }
  return bulk + 1.0 / cell_over_d_max;
}

ParticleCounts particle_counts(const SpecimenSpec& s) {
  validate(s);
  ParticleCounts c;
  c.coarse = s.coarse_count;
  if (s.cell_over_d_max) {
    // L^3 = (1 + e) V_s, V_s = N_c v_c / (1 - f) (mean volumes), L = ratio d_max.
    const double ratio = *s.cell_over_d_max;
    const double cube = std::pow(ratio * (1.0 + s.size_spread), 3);  // (L / d_c)^3, d_max = d_c (1 + spread)
    const double volume_factor = 1.0 + s.size_spread * s.size_spread;
    c.coarse = std::max<std::int64_t>(
        1, std::llround(cube * (1.0 - s.fines_content) /
                        ((1.0 + estimated_packed_void_ratio(s.fines_content, ratio)) * volume_factor * std::numbers::pi / 6.0)));
  }
  c.fine = s.fine_count ? *s.fine_count
                        : std::llround(nearest_fine_count(s.fines_content, static_cast<double>(c.coarse), s.size_ratio));
  c.fines_content = fines_content_of(c.coarse, c.fine, s.size_ratio);
  return c;
}

namespace {

// Each fraction's radii: all equal without a spread; else uniform in
// mean (1 +- spread), from their own generator (so the positions' stream is
// the same as without a spread) and, unless fine_count fixes them, as many
// fines as bring the fines' volume nearest to f / (1 - f) times the drawn
// coarse volume: the fines content exact to one particle.
struct SpecimenRadii {
  std::vector<double> coarse, fine;
};

SpecimenRadii draw_radii(const SpecimenSpec& s, const ParticleCounts& counts) {
  const double rc = 0.5 * s.coarse_diameter, rf = rc / s.size_ratio;
  SpecimenRadii out;
  if (s.size_spread == 0) {
    out.coarse.assign(static_cast<std::size_t>(counts.coarse), rc);
    out.fine.assign(static_cast<std::size_t>(counts.fine), rf);
    return out;
  }
  std::mt19937_64 rng(s.seed ^ 0x5bd1e9955bd1e995ULL);
  const auto draw = [&](double mean) { return mean * (1.0 + s.size_spread * (2.0 * uniform(rng) - 1.0)); };
  double coarse_volume = 0.0;
  for (std::int64_t k = 0; k < counts.coarse; ++k) {
    const double r = draw(rc);
    out.coarse.push_back(r);
    coarse_volume += r * r * r;
  }
  if (s.fine_count) {
    for (std::int64_t k = 0; k < *s.fine_count; ++k) out.fine.push_back(draw(rf));
  } else if (s.fines_content > 0) {
    const double target = s.fines_content / (1.0 - s.fines_content) * coarse_volume;
    double fine_volume = 0.0;
    for (;;) {
      const double r = draw(rf), v = r * r * r;
      // Take it if that brings the fines' volume nearer the target.
      if (fine_volume + v - target >= target - fine_volume) break;
      out.fine.push_back(r);
      fine_volume += v;
    }
  }
  // Largest first within a fraction: random sequential placement fits
  // the small ones into the gaps the large ones leave.
  std::sort(out.coarse.begin(), out.coarse.end(), std::greater<>());
  std::sort(out.fine.begin(), out.fine.end(), std::greater<>());
  return out;
}

double cubed_sum(const std::vector<double>& radii) {
  double sum = 0.0;
  for (const double r : radii) sum += r * r * r;
  return sum;
}

}  // namespace

double pack_memory_estimate(std::int64_t particles) {
  return 2048.0 * static_cast<double>(particles) + 64.0 * 1024 * 1024;
}

PlacedSpecimen place_random(const SpecimenSpec& s, const PlacementProgress& progress, dem::ParticleOrder order) {
  PlacedSpecimen out;
  out.counts = particle_counts(s);
  const SpecimenRadii radii = draw_radii(s, out.counts);
  out.counts.fine = static_cast<std::int64_t>(radii.fine.size());
  // One size per fraction: count times r^3, as before the spread existed,
  // so that such specimens keep their bits.
  const double rc = 0.5 * s.coarse_diameter, rf = rc / s.size_ratio;
  const double coarse_volume = s.size_spread > 0 ? cubed_sum(radii.coarse)
                                                 : static_cast<double>(out.counts.coarse) * rc * rc * rc;
  const double fine_volume =
      s.size_spread > 0 ? cubed_sum(radii.fine) : static_cast<double>(out.counts.fine) * rf * rf * rf;
  if (s.size_spread > 0) out.counts.fines_content = fine_volume / (fine_volume + coarse_volume);
  const double solid = 4.0 / 3.0 * std::numbers::pi * (coarse_volume + fine_volume);
  const double side = std::cbrt(solid / s.placement_solid_fraction);
  out.walls = dem::make_box_walls(dem::Vec3::Zero(), dem::Vec3::Constant(side));

  // Sorted largest first; at size ratio 1 with a spread a fine can be the largest.
  const double r_max = std::max(radii.coarse.front(), radii.fine.empty() ? 0.0 : radii.fine.front());
  std::mt19937_64 rng(s.seed);
  PlacementGrid grid(2 * r_max, static_cast<int>(side / (2 * r_max)) + 1);
  const auto total = static_cast<std::int64_t>(radii.coarse.size() + radii.fine.size());
  const auto place = [&](const std::vector<double>& fraction_radii, dem::Fraction fraction) {
    for (const double r : fraction_radii) {
      if (progress && static_cast<std::int64_t>(out.particles.size()) % kPlacementReport == 0)
        progress(static_cast<std::int64_t>(out.particles.size()), total);
      for (int attempt = 0;; ++attempt) {
        if (attempt > 100000)
          throw InputError("specimen: could not place particle " + std::to_string(out.particles.size()) +
                           " without overlap; lower specimen.placement_solid_fraction");
        const dem::Vec3 x(r + (side - 2 * r) * uniform(rng), r + (side - 2 * r) * uniform(rng),
                          r + (side - 2 * r) * uniform(rng));
        if (grid.overlaps(out.particles, x, r)) continue;
        grid.insert(x, static_cast<std::int32_t>(out.particles.size()));
        out.particles.add(x, r, fraction);
        break;
      }
    }
  };
  place(radii.coarse, dem::Fraction::coarse);
  place(radii.fine, dem::Fraction::fine);
  if (progress) progress(total, total);
  // Numbered along a space-filling curve, by default a Z-order one
  // (dem/space_order.hpp: measured on 10^4 packed spheres, 1.13x on one
  // thread and 1.9x on two against random numbering), the ids this order:
  // the numbering of the pack's states.
  out.particles = dem::reordered(out.particles, dem::spatial_order(out.particles, 2 * r_max, false, order));
  std::iota(out.particles.id.begin(), out.particles.id.end(), std::int64_t{0});
  return out;
}

}  // namespace triax::protocols
