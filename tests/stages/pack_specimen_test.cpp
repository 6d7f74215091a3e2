// triax-pack's specimen keys: exact counts (specimen.fine_count), a size
// spread, a cell sized by cell_over_d_max, a target void ratio reached by a
// search over the packing friction, size ratio 3, and their bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "core/run_program.hpp"
#include "io/hdf5.hpp"
#include "io/state_file.hpp"
#include "protocols/specimen.hpp"
#include "stage/pack_stage.hpp"
#include "stage/program.hpp"
#include "stage/stop_signal.hpp"

namespace triax::stage {
namespace {

namespace fs = std::filesystem;

std::string out_in(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / "pack_specimen_test" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return (dir / "pack.h5").string();
}

struct Outcome {
  int status = -1;
  std::string errors;
};

// A small, quickly packed specimen unless the sets say otherwise.
Outcome pack(const std::string& out, std::vector<std::string> sets) {
  StageOptions o;
  o.out = out;
  o.sets = std::move(sets);
  o.sets.push_back("pack.unbalanced_ratio_limit=1e-3");
  o.threads = 1;
  o.quiet = true;
  o.checkpoint_seconds = -1;
  ::testing::internal::CaptureStdout();
  ::testing::internal::CaptureStderr();
  Outcome outcome;
  outcome.status = core::run_program("triax-pack", [&] { return run_pack_stage(o); });
  outcome.errors = ::testing::internal::GetCapturedStderr();
  ::testing::internal::GetCapturedStdout();
  return outcome;
}

io::hdf5::Id open_file(const std::string& path) {
  return io::hdf5::Id(io::hdf5::check(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), "open " + path), H5Fclose);
}
double root_double(const std::string& path, const std::string& name) {
  return io::hdf5::read_double_attribute(open_file(path).get(), name);
}

bool mentions(const Outcome& o, const std::string& text) { return o.errors.find(text) != std::string::npos; }

double cube(double r) { return r * r * r; }

// Spread: every diameter within mean (1 +- s), the means within 4 standard
// errors (uniform: sd = s / sqrt(3) per diameter), and the fines content
// exact to one particle: no other fines count would be nearer the target.
TEST(SpecimenRecipe, SpreadDiametersLieInTheBandAverageTheMeanAndKeepTheFinesContent) {
  protocols::SpecimenSpec spec;
  spec.fines_content = 0.2;
  spec.coarse_count = 400;
  spec.size_spread = 0.2;
  spec.seed = 5;
  spec.placement_solid_fraction = 0.1;
  const protocols::PlacedSpecimen placed = protocols::place_random(spec);
  const double rc = 0.5 * spec.coarse_diameter, rf = rc / spec.size_ratio;
  double sum[2] = {0, 0}, volume[2] = {0, 0};
  std::int64_t count[2] = {0, 0};
  for (std::size_t p = 0; p < placed.particles.size(); ++p) {
    const int k = placed.particles.fraction[p] == dem::Fraction::fine ? 1 : 0;
    const double mean = k ? rf : rc, r = placed.particles.radius[p];
    EXPECT_GE(r, mean * 0.8 * (1 - 1e-12));
    EXPECT_LE(r, mean * 1.2 * (1 + 1e-12));
    sum[k] += r;
    volume[k] += cube(r);
    ++count[k];
  }
  ASSERT_EQ(count[0], 400);
  ASSERT_EQ(count[1], placed.counts.fine);
  const double se_coarse = 0.2 / std::sqrt(3.0) / std::sqrt(400.0), se_fine = 0.2 / std::sqrt(3.0) / std::sqrt(count[1]);
  EXPECT_NEAR(sum[0] / count[0] / rc, 1.0, 4 * se_coarse);
  EXPECT_NEAR(sum[1] / count[1] / rf, 1.0, 4 * se_fine);
  // f / (1 - f) V_c is the fines' volume for f: the drawn fines miss it by
  // at most half the largest fine (the last one taken brought it nearer,
  // the next would not have).
  const double target = 0.2 / 0.8 * volume[0];
  EXPECT_LE(std::abs(volume[1] - target), 0.5 * cube(1.2 * rf));
  EXPECT_NEAR(placed.counts.fines_content, volume[1] / (volume[1] + volume[0]), 1e-14);
  // Not one size: the spread is real (the extremes reach near the band's ends).
  const auto [lo, hi] = std::minmax_element(placed.particles.radius.begin(), placed.particles.radius.begin() + 400);
  EXPECT_LT(*lo, 0.82 * rc);
  EXPECT_GT(*hi, 1.18 * rc);
}

TEST(SpecimenRecipe, SpreadIsReproducibleInTheSeedAndZeroSpreadIsOneSize) {
  protocols::SpecimenSpec spec;
  spec.fines_content = 0.1;
  spec.coarse_count = 50;
  spec.size_spread = 0.3;
  const auto a = protocols::place_random(spec), b = protocols::place_random(spec);
  EXPECT_EQ(a.particles.radius, b.particles.radius);
  EXPECT_EQ(a.particles.position, b.particles.position);
  spec.size_spread = 0;
  const auto c = protocols::place_random(spec);
  for (std::size_t p = 0; p < c.particles.size(); ++p)
    EXPECT_EQ(c.particles.radius[p], c.particles.fraction[p] == dem::Fraction::fine ? 0.25 * 0.108e-3 : 0.108e-3);
}

// Table 3's way: both counts exact, the fines content what they give.
TEST(PackSpecimen, ExactCountsAreKeptAndTheFinesContentFollows) {
  const std::string out = out_in("exact_counts");
  ASSERT_EQ(pack(out, {"specimen.coarse_count=12", "specimen.fine_count=150"}).status, 0);
  const dem::SystemState state = io::read_state(out);
  const auto fines = std::count(state.particles.fraction.begin(), state.particles.fraction.end(), dem::Fraction::fine);
  EXPECT_EQ(fines, 150);
  EXPECT_EQ(static_cast<std::int64_t>(state.particles.size()) - fines, 12);
  // f = (150 / 64) / (150 / 64 + 12)
  EXPECT_NEAR(root_double(out, "fines_content"), (150.0 / 64) / (150.0 / 64 + 12), 1e-12);
}

// Fig. 16's size ratio 3: N_f = round(0.2 / 0.8 * 20 * 27) = 135.
TEST(PackSpecimen, SizeRatioThreePacks) {
  const std::string out = out_in("size_ratio_3");
  ASSERT_EQ(pack(out, {"specimen.fines_content=0.2", "specimen.coarse_count=20", "specimen.size_ratio=3"}).status, 0);
  const dem::SystemState state = io::read_state(out);
  EXPECT_EQ(std::count(state.particles.fraction.begin(), state.particles.fraction.end(), dem::Fraction::fine), 135);
  const auto [lo, hi] = std::minmax_element(state.particles.radius.begin(), state.particles.radius.end());
  EXPECT_DOUBLE_EQ(*hi / *lo, 3.0);
  EXPECT_NEAR(root_double(out, "fines_content"), 0.2, 0.2 / 135);
}

// The packed cell's edge over the largest diameter within 5 % of the
// request, monodisperse and binary.
TEST(PackSpecimen, CellSizedByCellOverDMaxLandsWithinFivePercent) {
  for (const auto& [f, ratio] : std::vector<std::pair<double, double>>{{0.0, 5.0}, {0.0, 7.0}, {0.2, 3.0}}) {
    const std::string out = out_in("cell_" + std::to_string(ratio));
    ASSERT_EQ(pack(out, {"specimen.fines_content=" + std::to_string(f), "specimen.cell_over_d_max=" + std::to_string(ratio)})
                  .status,
              0);
    const double achieved = root_double(out, "cell_size_over_d_max");
    EXPECT_NEAR(achieved / ratio, 1.0, 0.05) << "f = " << f << ", asked " << ratio << ", got " << achieved;
    EXPECT_EQ(root_double(out, "cell_size_over_d_max_target"), ratio);
  }
}

// A target between the frictionless and the loosest pack of this specimen
// (60 spheres: e from 1.00 to 1.07, measured) is met within the tolerance
// by a packing friction above 0, and the trials are stored.
TEST(PackSpecimen, TargetVoidRatioIsReachedWithinTheTolerance) {
  const std::string out = out_in("target");
  ASSERT_EQ(pack(out, {"specimen.coarse_count=60", "pack.target_void_ratio=1.03"}).status, 0);
  EXPECT_NEAR(root_double(out, "void_ratio"), 1.03, 0.005);
  EXPECT_GT(root_double(out, "friction"), 0.0);
  EXPECT_EQ(root_double(out, "target_void_ratio"), 1.03);
  EXPECT_GE(io::read_state(out).particles.size(), 60u);
}

// The search resumes exactly: stopped after every chunk of steps (as SIGINT
// would), across trials, it ends in the uninterrupted run's bytes.
TEST(PackSpecimen, TargetSearchResumedAfterEveryChunkEqualsUninterrupted) {
  const std::string whole = out_in("target_whole"), pieces = out_in("target_pieces");
  const std::vector<std::string> sets = {"specimen.coarse_count=60", "pack.target_void_ratio=1.03"};
  ASSERT_EQ(pack(whole, sets).status, 0);
  StageOptions o;
  o.out = pieces;
  o.sets = sets;
  o.sets.push_back("pack.unbalanced_ratio_limit=1e-3");
  o.threads = 1;
  o.quiet = true;
  o.checkpoint_seconds = 0;
  int status = 3, runs = 0;
  for (; status == 3 && runs < 1000; ++runs) {
    stage::request_stop();
    ::testing::internal::CaptureStdout();
    status = core::run_program("triax-pack", [&] { return run_pack_stage(o); });
    ::testing::internal::GetCapturedStdout();
    stage::clear_stop_request();
    o.resume = true;
  }
  ASSERT_EQ(status, 0);
  EXPECT_GT(runs, 20);  // many pieces, so trials were cut
  std::ifstream a(whole, std::ios::binary), b(pieces, std::ios::binary);
  const std::string bytes_a{std::istreambuf_iterator<char>(a), {}}, bytes_b{std::istreambuf_iterator<char>(b), {}};
  EXPECT_TRUE(bytes_a == bytes_b) << "resumed search differs from the uninterrupted one";
}

TEST(PackSpecimen, UnreachableTargetsAreRefusedWithTheMeasuredRange) {
  const std::string out = out_in("unreachable");
  for (const char* target : {"pack.target_void_ratio=0.5", "pack.target_void_ratio=2.0"}) {
    const Outcome o = pack(out, {"specimen.coarse_count=60", target});
    EXPECT_EQ(o.status, 2) << o.errors;
    EXPECT_TRUE(mentions(o, "reachable range")) << o.errors;
    EXPECT_TRUE(mentions(o, "pack.target_void_ratio")) << o.errors;
    EXPECT_FALSE(fs::exists(out));
  }
}

// Bad input: exit 2, the key and its range (or the conflicting key) named,
// nothing written.
TEST(PackSpecimen, BadSpecimenKeysAreRefusedByNameAndRange) {
  const std::string out = out_in("bad");
  const std::vector<std::pair<std::vector<std::string>, std::vector<std::string>>> cases = {
      {{"specimen.fine_count=-3"}, {"specimen.fine_count"}},
      {{"specimen.fine_count=2.5"}, {"specimen.fine_count", "integer"}},
      {{"specimen.coarse_count=-1"}, {"specimen.coarse_count"}},
      {{"specimen.size_spread=0.5"}, {"specimen.size_spread", "[0, 0.5)"}},
      {{"specimen.size_spread=-0.1"}, {"specimen.size_spread", "[0, 0.5)"}},
      {{"specimen.cell_over_d_max=8", "specimen.coarse_count=100"}, {"specimen.cell_over_d_max", "specimen.coarse_count"}},
      {{"specimen.cell_over_d_max=1"}, {"specimen.cell_over_d_max", "[2, 1000]"}},
      {{"specimen.fines_content=0", "specimen.fine_count=10"}, {"specimen.fine_count", "specimen.fines_content = 0"}},
      // round(0.05 / 0.95 * 3775 * 64) = 12716, Table 3 has 12699: 17 fines apart.
      {{"specimen.fines_content=0.05", "specimen.coarse_count=3775", "specimen.fine_count=12699"},
       {"specimen.fine_count = 12699", "specimen.fines_content = 0.05", "12715.8"}},
      {{"pack.target_void_ratio=0.6", "pack.friction=0.3"}, {"pack.friction", "pack.target_void_ratio"}},
      {{"pack.target_void_ratio=-1"}, {"pack.target_void_ratio"}},
      {{"pack.target_max_trials=5"}, {"pack.target_max_trials", "pack.target_void_ratio"}},
      {{"pack.precompression_factor=0.5"}, {"pack.precompression_factor"}},
  };
  for (const auto& [sets, words] : cases) {
    const Outcome o = pack(out, sets);
    EXPECT_EQ(o.status, 2) << sets.front() << ": " << o.errors;
    for (const std::string& w : words) EXPECT_TRUE(mentions(o, w)) << sets.front() << ": " << o.errors;
    EXPECT_FALSE(fs::exists(out)) << sets.front();
  }
}

// Agreement within one fine particle's mass is accepted: 0.05 / 0.95 x
// 3775 x 64 = 12715.8 fines, so 12715 and 12716 agree, 12717 does not.
TEST(PackSpecimen, FineCountAgreeingWithTheFinesContentIsAccepted) {
  protocols::SpecimenSpec spec;
  spec.fines_content = 0.05;
  spec.coarse_count = 3775;
  spec.fine_count = 12715;
  EXPECT_NO_THROW(protocols::validate(spec));
  spec.fine_count = 12716;
  EXPECT_NO_THROW(protocols::validate(spec));
  spec.fine_count = 12717;
  EXPECT_THROW(protocols::validate(spec), InputError);
  spec.fines_content_given = false;  // the count alone decides
  EXPECT_NO_THROW(protocols::validate(spec));
}

}  // namespace
}  // namespace triax::stage
