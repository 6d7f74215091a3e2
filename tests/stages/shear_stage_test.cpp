// triax-shear: a drained shear of a small dense specimen (physics),
// resume and thread-count reproducibility, and bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "core/input_error.hpp"
#include "core/run_program.hpp"
#include "dem/measurements.hpp"
#include "dem/system.hpp"
#include "io/hdf5.hpp"
#include "io/state_file.hpp"
#include "io/xdmf_check.hpp"
#include "protocols/isotropic_compression.hpp"
#include "protocols/shear_protocol.hpp"
#include "protocols/specimen.hpp"
#include "stage/checkpoint_file.hpp"
#include "stage/program.hpp"
#include "stage/shear_stage.hpp"
#include "stage/stage_run.hpp"
#include "stage/stop_signal.hpp"

namespace triax {
namespace {

namespace fs = std::filesystem;
using dem::Mat3;
using dem::Vec3;

// ---------------------------------------------------------------------------
// Helpers

fs::path fresh_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir = fs::path(::testing::TempDir()) / "shear_stage_test" / info->name();
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string bytes_of(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

const io::Provenance kTestProvenance{"shear_stage_test", "v0-test", "", {}};

// A dense specimen of 300 equal spheres (d = 0.216 mm) at 100 kPa, made as
// the study makes one: frictionless compression (the densest state), then
// mu = 0.5 and equilibrium again at 100 kPa. Made once per test run.
const dem::SystemState& dense_specimen() {
  static const dem::SystemState state = [] {
    protocols::SpecimenSpec spec;
    spec.fines_content = 0.0;
    spec.coarse_count = 300;
    spec.seed = 7;
    const protocols::PlacedSpecimen placed = protocols::place_random(spec);
    dem::Material frictionless;
    frictionless.friction = 0.0;
    dem::System system(placed.particles, placed.walls, frictionless, dem::Numerics{});
    protocols::CompressionSettings c;
    c.target_stress = 100e3;
    const bool packed = protocols::compress_isotropically(system, c).converged;
    system.set_friction(0.5);
    const bool consolidated = protocols::compress_isotropically(system, c).converged;
    EXPECT_TRUE(packed && consolidated);
    return system.state();
  }();
  return state;
}

// A quick specimen for the tests of reproducibility and input handling,
// where physics does not matter: 300 spheres (mu = 0.5) pressed for 3000
// steps towards 100 kPa, touching but not in equilibrium. (ctest runs each
// test in its own process, so the dense specimen's packing is kept to the
// two tests that need it.)
const dem::SystemState& quick_specimen() {
  static const dem::SystemState state = [] {
    protocols::SpecimenSpec spec;
    spec.coarse_count = 300;
    spec.seed = 5;
    spec.placement_solid_fraction = 0.3;
    const protocols::PlacedSpecimen placed = protocols::place_random(spec);
    dem::System system(placed.particles, placed.walls, dem::Material{}, dem::Numerics{});
    protocols::CompressionSettings c;
    c.target_stress = 100e3;
    c.max_steps = 3000;
    protocols::compress_isotropically(system, c);
    EXPECT_GT(dem::mean_coordination_number(system), 2.0);
    return system.state();
  }();
  return state;
}

// A specimen as a consolidation artifact: /states/100000 and, for the
// selection tests only, the same particles labelled 20 kPa.
std::string write_consolidation(const fs::path& dir, const dem::SystemState& specimen) {
  const std::string path = (dir / "consolidation.h5").string();
  io::ArtifactWriter writer(path, kTestProvenance);
  io::write_state(writer, "/states/100000", specimen, "consolidate", 100e3);
  io::write_state(writer, "/states/20000", specimen, "consolidate", 20e3);
  writer.commit();
  return path;
}

// A specimen as a single state file (the state at "/"), labelled 100 kPa.
std::string write_single_state(const fs::path& dir, const dem::SystemState& specimen) {
  const std::string path = (dir / "state.h5").string();
  io::ArtifactWriter writer(path, kTestProvenance);
  io::write_state(writer, "/", specimen, "consolidate", 100e3);
  writer.commit();
  return path;
}

// Rate for I = rate d / sqrt(p / rho) ~ 1e-3 at 100 kPa with d = 0.216 mm,
// rho = 2530 kg/m^3 (sqrt(p / rho) = 6.29 m/s): 29 1/s. The study's rates
// give I ~ 1e-5 and would take minutes here.
constexpr double kFastRate = 29.0;

stage::StageOptions options_for(const std::string& in, const fs::path& out, std::vector<std::string> sets) {
  stage::StageOptions o;
  o.inputs = {in};
  o.out = out.string();
  o.sets = std::move(sets);
  o.threads = 1;
  o.quiet = true;
  o.checkpoint_seconds = -1;  // only on a stop: the tests decide when
  return o;
}

// The exit status the program would give, with its stderr.
int run_stage(const stage::StageOptions& o, std::string* error_text = nullptr) {
  ::testing::internal::CaptureStderr();
  ::testing::internal::CaptureStdout();
  const int code = core::run_program("triax-shear", [&] { return stage::run_shear_stage(o); });
  const std::string err = ::testing::internal::GetCapturedStderr();
  (void)::testing::internal::GetCapturedStdout();
  if (error_text) *error_text = err;
  return code;
}

double root_attribute(const std::string& path, const std::string& name) {
  io::hdf5::silence_error_printing();
  const io::hdf5::Id file(io::hdf5::check(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), "open " + path),
                          H5Fclose);
  return io::hdf5::read_double_attribute(file.get(), name);
}

// Column `name` of a table.
std::vector<double> column(const core::Table& t, const std::string& name) {
  const auto it = std::find(t.columns.begin(), t.columns.end(), name);
  EXPECT_NE(it, t.columns.end()) << name;
  std::vector<double> v;
  if (it == t.columns.end()) return v;
  const auto c = static_cast<std::size_t>(it - t.columns.begin());
  for (const auto& row : t.rows) v.push_back(row[c]);
  return v;
}

// ---------------------------------------------------------------------------
// The shear's physics

TEST(ShearStage, DenseSpecimenContractsThenDilatesWithAPeakInThePhysicalRange) {
  // 300 spheres, mu = 0.5, 100 kPa, sheared to 20 % at 4 1/s (I ~ 1.4e-4:
  // ten times the study's I ~ 1e-5 so that it takes seconds, slow enough
  // for the servo to hold the lateral walls within 1 %).
  const fs::path dir = fresh_dir();
  const std::string in = write_consolidation(dir, dense_specimen());
  const fs::path out = dir / "shear.h5";
  std::string err;
  ASSERT_EQ(run_stage(options_for(in, out, {"shear.confining_pressure_kpa=100", "shear.strain_rate_per_s=4"}), &err), 0)
      << err;
  // The stage warns: I > 1e-4 is not quasi-static.
  EXPECT_NE(err.find("inertial number"), std::string::npos) << err;

  const core::Table h = io::read_table(out.string(), "/history");
  // Default record interval final / 500: a row at the start and 500 more.
  EXPECT_EQ(h.rows.size(), 501u);
  const auto ea = column(h, "axial_strain"), ev = column(h, "volumetric_strain"), eta = column(h, "stress_ratio");
  EXPECT_NEAR(ea.back(), 0.20, 1e-6);

  // Dense sand contracts first, then dilates past its initial volume (Rowe's
  // stress-dilatancy; Thornton 2000 Geotechnique 50(1), dense samples).
  const auto ev_max = std::max_element(ev.begin(), ev.end());
  EXPECT_GT(*ev_max, 0.0);
  EXPECT_LT(ea[static_cast<std::size_t>(ev_max - ev.begin())], 0.02);
  EXPECT_LT(ev.back(), *ev_max - 0.01);
  EXPECT_LT(ev.back(), 0.0);

  // Peak stress ratio of dense frictional spheres (mu = 0.5): 0.8-1.3
  // (Thornton 2000; the study's Fig. 10: 1.0-1.3).
  const double peak = root_attribute(out.string(), "peak_stress_ratio");
  EXPECT_EQ(peak, *std::max_element(eta.begin(), eta.end()));
  EXPECT_GT(peak, 0.8);
  EXPECT_LT(peak, 1.3);
  EXPECT_EQ(root_attribute(out.string(), "confining_pressure"), 100e3);
  EXPECT_EQ(root_attribute(out.string(), "fines_content"), 0.0);
  EXPECT_EQ(root_attribute(out.string(), "density_scale"), 1.0);

  // The servo holds the lateral walls within 1 % throughout (the issue's
  // bound). Its lag grows with the rate: measured 0.3 % at I = 8.6e-5,
  // 0.75 % at 1.4e-4, 1.2 % at 2.4e-4, 4 % at 1e-3.
  const auto lateral = column(h, "lateral_stress_error");
  EXPECT_LT(*std::max_element(lateral.begin() + 1, lateral.end()), 0.01);

  // Axial-deviator sub-network ratios close on the contact tensor's; a
  // specimen without fines has no CF or FF contacts.
  const auto etac = column(h, "stress_ratio_contacts"), cc = column(h, "stress_ratio_cc"),
             cf = column(h, "stress_ratio_cf"), ff = column(h, "stress_ratio_ff"), w = column(h, "stress_ratio_walls");
  for (std::size_t r = 0; r < h.rows.size(); ++r) {
    EXPECT_NEAR(cc[r] + cf[r] + ff[r] + w[r], etac[r], 1e-12) << r;
    EXPECT_EQ(cf[r], 0.0);
    EXPECT_EQ(ff[r], 0.0);
  }

  // States at the default strains and at the peak.
  for (const char* name : {"axial_strain_0.01", "axial_strain_0.05", "axial_strain_0.1", "axial_strain_0.2", "peak"}) {
    const dem::SystemState s = io::read_state(out.string(), std::string("/states/") + name);
    EXPECT_EQ(s.particles.size(), dense_specimen().particles.size()) << name;
  }
  const dem::SystemState peak_state = io::read_state(out.string(), "/states/peak");
  const double h0 = dense_specimen().walls.length(2);
  EXPECT_NEAR((h0 - peak_state.walls.length(2)) / h0, root_attribute(out.string(), "peak_axial_strain"), 1e-12);

  // Beside it, the ParaView view of every state: particles and contacts,
  // every reference resolving to a dataset of the declared shape and type.
  const std::string xdmf = bytes_of(dir / "shear.xdmf");
  for (const char* name : {"axial_strain_0.01", "axial_strain_0.05", "axial_strain_0.1", "axial_strain_0.2", "peak"}) {
    EXPECT_NE(xdmf.find(std::string("<Grid Name=\"") + name + "\""), std::string::npos) << name;
    EXPECT_NE(xdmf.find(std::string("<Grid Name=\"") + name + " contacts\""), std::string::npos) << name;
  }
  EXPECT_NE(xdmf.find("shear.h5:/states/peak/contacts/shear_force"), std::string::npos);
  const std::vector<std::string> problems = io::testing::xdmf_problems(dir / "shear.xdmf");
  EXPECT_TRUE(problems.empty()) << io::testing::xdmf_problem_text(problems);
}

TEST(ShearStage, QuasiStaticShearHoldsTheLateralStressAndWallsMatchContacts) {
  // At 2.5 1/s (I ~ 8.6e-5 < 1e-4) to 1.5 %: at the fast test's I ~ 1e-3
  // the servo lags by up to 4 % and the wall and contact ratios differ by
  // up to 7 % (inertia), so the quasi-static checks run here. Single state
  // input: the confining pressure defaults to the state's own.
  const fs::path dir = fresh_dir();
  const std::string in = write_single_state(dir, dense_specimen());
  const fs::path out = dir / "shear.h5";
  std::string err;
  ASSERT_EQ(run_stage(options_for(in, out,
                                  {"shear.strain_rate_per_s=2.5", "shear.final_axial_strain=0.015",
                                   "shear.record_interval_strain=0.0005"}),
                      &err),
            0)
      << err;
  EXPECT_EQ(err.find("inertial number"), std::string::npos) << err;
  EXPECT_EQ(root_attribute(out.string(), "confining_pressure"), 100e3);

  const core::Table h = io::read_table(out.string(), "/history");
  ASSERT_EQ(h.rows.size(), 31u);
  const auto lateral = column(h, "lateral_stress_error"), eta = column(h, "stress_ratio"),
             etac = column(h, "stress_ratio_contacts"), inertial = column(h, "inertial_number");
  // Servo target: every lateral wall within 1 % of 100 kPa after the start.
  for (std::size_t r = 1; r < h.rows.size(); ++r) EXPECT_LT(lateral[r], 0.01) << r;
  // Static equilibrium makes the contact tensor (walls included) the walls'
  // boundary integral (PHYSICS.md, Measurements): within 2 % when quasi-static.
  EXPECT_NEAR(etac[0], eta[0], 0.002);  // isotropic start: both ~ 0
  for (std::size_t r = 1; r < h.rows.size(); ++r) {
    EXPECT_GT(eta[r], 0.1) << r;
    EXPECT_NEAR(etac[r] / eta[r], 1.0, 0.02) << r;
    EXPECT_LT(inertial[r], stage::kQuasiStaticInertialNumber) << r;
  }
}

// ---------------------------------------------------------------------------
// Reproducibility

TEST(ShearStage, ResumedRunEqualsUninterruptedByteForByte) {
  const fs::path dir = fresh_dir();
  const std::string in = write_consolidation(dir, quick_specimen());
  // 3095 steps; the stop comes after the first chunk of 2000 steps, past the
  // state at 0.3 % (924 steps) and before the one at 1 %.
  const std::vector<std::string> sets = {"shear.confining_pressure_kpa=100", "shear.strain_rate_per_s=29",
                                         "shear.final_axial_strain=0.01", "shear.record_interval_strain=0.0005",
                                         "shear.state_strains=[0.003, 0.01]"};
  ASSERT_EQ(run_stage(options_for(in, dir / "whole.h5", sets)), 0);

  stage::StageOptions o = options_for(in, dir / "resumed.h5", sets);
  const std::string checkpoint = io::checkpoint_path_for(o.out);
  stage::request_stop();
  std::string err;
  const int stopped = run_stage(o, &err);
  stage::clear_stop_request();
  ASSERT_EQ(stopped, 3) << err;
  EXPECT_NE(err.find(checkpoint), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(o.out));
  const protocols::ProtocolCheckpoint c = stage::read_checkpoint(checkpoint);
  EXPECT_EQ(c.scalars.at("steps"), 2000.0);
  EXPECT_LT(c.scalars.at("steps"), c.scalars.at("total_steps"));
  EXPECT_EQ(c.states.count("axial_strain_0.003"), 1u);
  EXPECT_EQ(c.states.count("axial_strain_0.01"), 0u);

  // A checkpoint of other parameters is refused (exit 2) and left alone.
  stage::StageOptions other = o;
  other.resume = true;
  other.sets.push_back("shear.servo_gain=0.4");
  EXPECT_EQ(run_stage(other, &err), 2);
  EXPECT_NE(err.find("other parameters"), std::string::npos) << err;

  o.resume = true;
  ASSERT_EQ(run_stage(o, &err), 0) << err;
  EXPECT_FALSE(fs::exists(checkpoint));
  EXPECT_EQ(bytes_of(dir / "whole.h5"), bytes_of(o.out));
}

TEST(ShearStage, OneThreadEqualsTwoThreads) {
  const dem::ScopedParallelMinimum threaded(1024);  // the specimen is small
  // 1200 spheres (the engine runs loops of fewer than 1024 elements on one
  // thread), compressed briefly: contacts, not equilibrium, are what counts.
  protocols::SpecimenSpec spec;
  spec.coarse_count = 1200;
  spec.seed = 11;
  spec.placement_solid_fraction = 0.3;
  const protocols::PlacedSpecimen placed = protocols::place_random(spec);
  dem::System system(placed.particles, placed.walls, dem::Material{}, dem::Numerics{});
  protocols::CompressionSettings c;
  c.target_stress = 100e3;
  c.max_steps = 4000;
  protocols::compress_isotropically(system, c);
  ASSERT_GT(dem::mean_coordination_number(system), 3.0);
  ASSERT_GT(system.particles().size(), 1024u);

  const fs::path dir = fresh_dir();
  const std::string in = (dir / "loose.h5").string();
  {
    io::ArtifactWriter writer(in, kTestProvenance);
    io::write_state(writer, "/", system.state(), "consolidate", 100e3);
    writer.commit();
  }
  // 371 steps: short, because on a loaded machine every one of the ~3
  // parallel loops per step may wait a scheduler slice at its barrier.
  const std::vector<std::string> sets = {"shear.strain_rate_per_s=29", "shear.final_axial_strain=0.0012",
                                         "shear.record_interval_strain=0.0004", "shear.state_strains=[0.001]"};
  stage::StageOptions one = options_for(in, dir / "one.h5", sets);
  stage::StageOptions two = options_for(in, dir / "two.h5", sets);
  two.threads = 2;
  ASSERT_EQ(run_stage(one), 0);
  ASSERT_EQ(run_stage(two), 0);
  EXPECT_EQ(bytes_of(one.out), bytes_of(two.out));
}

TEST(ShearStage, StrainRateFollowsTheScheduleUnlessGiven) {
  const fs::path dir = fresh_dir();
  const std::string in = write_single_state(dir, quick_specimen());
  std::string err;
  // Without a rate: Table 4 of the study, 1 1/s at >= 100 kPa.
  ASSERT_EQ(run_stage(options_for(in, dir / "table4.h5", {"shear.final_axial_strain=0.0001"}), &err), 0) << err;
  EXPECT_EQ(root_attribute((dir / "table4.h5").string(), "strain_rate"), 1.0);
  // A schedule of one's own: the rate of the last pressure at or below 100 kPa.
  const std::vector<std::string> schedule = {"shear.final_axial_strain=0.0005",
                                             "shear.strain_rate_schedule_kpa=[10, 100, 200]",
                                             "shear.strain_rate_schedule_per_s=[0.1, 29, 0.2]"};
  ASSERT_EQ(run_stage(options_for(in, dir / "own.h5", schedule), &err), 0) << err;
  EXPECT_EQ(root_attribute((dir / "own.h5").string(), "strain_rate"), 29.0);
  // An explicit rate wins.
  std::vector<std::string> explicit_rate = schedule;
  explicit_rate.push_back("shear.strain_rate_per_s=35");
  ASSERT_EQ(run_stage(options_for(in, dir / "explicit.h5", explicit_rate), &err), 0) << err;
  EXPECT_EQ(root_attribute((dir / "explicit.h5").string(), "strain_rate"), 35.0);
  // Lists of different lengths: refused, naming both keys.
  EXPECT_EQ(run_stage(options_for(in, dir / "bad.h5", {"shear.strain_rate_schedule_per_s=[1, 2]"}), &err), 2);
  EXPECT_NE(err.find("shear.strain_rate_schedule_kpa and shear.strain_rate_schedule_per_s"), std::string::npos) << err;
}

TEST(ShearStage, AnInertialNumberSetsTheRateAtTheConfiningPressure) {
  const fs::path dir = fresh_dir();
  const std::string in = write_single_state(dir, quick_specimen());
  // Eq. 4 by hand: one fraction, so d is its mean diameter; rho unscaled.
  double diameter_sum = 0.0;
  for (double r : quick_specimen().particles.radius) diameter_sum += 2.0 * r;
  const double d = diameter_sum / static_cast<double>(quick_specimen().particles.size());
  const double rate = 1e-3 * std::sqrt(100e3 / dem::Material{}.density) / d;
  std::string err;
  const std::vector<std::string> sets = {"shear.inertial_number=1e-3", "shear.final_axial_strain=0.0005",
                                         "shear.max_inertial_number=1"};
  ASSERT_EQ(run_stage(options_for(in, dir / "i.h5", sets), &err), 0) << err;
  EXPECT_NEAR(root_attribute((dir / "i.h5").string(), "strain_rate"), rate, 1e-12 * rate);
  EXPECT_EQ(root_attribute((dir / "i.h5").string(), "inertial_number_target"), 1e-3);
  // The same run at that rate given as a number: the same history.
  ASSERT_EQ(run_stage(options_for(in, dir / "r.h5", {"shear.strain_rate_per_s=" + std::to_string(rate),
                                                       "shear.final_axial_strain=0.0005",
                                                       "shear.max_inertial_number=1"}), &err), 0) << err;
  EXPECT_NEAR(root_attribute((dir / "r.h5").string(), "max_inertial_number"),
              root_attribute((dir / "i.h5").string(), "max_inertial_number"), 1e-5);
  // Both keys: refused, naming both.
  std::vector<std::string> both = sets;
  both.push_back("shear.strain_rate_per_s=3");
  EXPECT_EQ(run_stage(options_for(in, dir / "both.h5", both), &err), 2);
  EXPECT_NE(err.find("shear.inertial_number and shear.strain_rate_per_s"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(dir / "both.h5"));
  EXPECT_EQ(run_stage(options_for(in, dir / "big.h5", {"shear.inertial_number=2"}), &err), 2);
  EXPECT_NE(err.find("shear.inertial_number"), std::string::npos) << err;
}

TEST(ShearStage, InertialNumberWarningFollowsItsLimit) {
  // 29 1/s gives I ~ 1e-3: above the default 1e-4, below a limit of 2e-3.
  const fs::path dir = fresh_dir();
  const std::string in = write_single_state(dir, quick_specimen());
  std::string err;
  const std::vector<std::string> fast = {"shear.final_axial_strain=0.0005", "shear.strain_rate_per_s=29"};
  ASSERT_EQ(run_stage(options_for(in, dir / "default.h5", fast), &err), 0) << err;
  EXPECT_NE(err.find("exceeds shear.max_inertial_number = 0.0001"), std::string::npos) << err;
  std::vector<std::string> accepted = fast;
  accepted.push_back("shear.max_inertial_number=2e-3");
  ASSERT_EQ(run_stage(options_for(in, dir / "accepted.h5", accepted), &err), 0) << err;
  EXPECT_EQ(err.find("warning"), std::string::npos) << err;
}

// ---------------------------------------------------------------------------
// Bad input

TEST(ShearStage, RefusesAnUnknownKey) {
  const fs::path dir = fresh_dir();
  const std::string in = write_single_state(dir, quick_specimen());
  std::string err;
  EXPECT_EQ(run_stage(options_for(in, dir / "out.h5", {"shear.strain_rate_per_sec=5"}), &err), 2);
  EXPECT_NE(err.find("unknown key 'shear.strain_rate_per_sec'"), std::string::npos) << err;
  EXPECT_NE(err.find("shear.strain_rate_per_s"), std::string::npos) << err;  // the suggestion
  // Other stages' sections are theirs to check.
  EXPECT_EQ(run_stage(options_for(in, dir / "out.h5",
                                  {"pack.pressure_kpa=10", "shear.final_axial_strain=0.0005",
                                   "shear.strain_rate_per_s=29"}),
                      &err),
            0)
      << err;
  // Out-of-range values name the key and the range.
  EXPECT_EQ(run_stage(options_for(in, dir / "bad.h5", {"shear.final_axial_strain=1.5"}), &err), 2);
  EXPECT_NE(err.find("shear.final_axial_strain"), std::string::npos) << err;
  EXPECT_NE(err.find("(0, 0.9]"), std::string::npos) << err;
  // A value only the protocol can refuse (it needs the specimen's time
  // step) is named by its key too, not by the protocol's field.
  EXPECT_EQ(run_stage(options_for(in, dir / "slow.h5", {"shear.strain_rate_per_s=1e-300"}), &err), 2);
  EXPECT_NE(err.find("shear.strain_rate_per_s: needs more than 9e15 steps"), std::string::npos) << err;
}

TEST(ShearStage, RefusesAConfiningPressureWithoutAState) {
  const fs::path dir = fresh_dir();
  const std::string in = write_consolidation(dir, quick_specimen());
  std::string err;
  EXPECT_EQ(run_stage(options_for(in, dir / "out.h5", {"shear.confining_pressure_kpa=50"}), &err), 2);
  EXPECT_NE(err.find("shear.confining_pressure_kpa = 50"), std::string::npos) << err;
  EXPECT_NE(err.find("20, 100 kPa"), std::string::npos) << err;
  // Several states and no choice: refused, listing them.
  EXPECT_EQ(run_stage(options_for(in, dir / "out.h5", {}), &err), 2);
  EXPECT_NE(err.find("20, 100 kPa"), std::string::npos) << err;
  // 1e-9 relative: 100 kPa (1 + 1e-8) is another pressure.
  EXPECT_EQ(run_stage(options_for(in, dir / "out.h5", {"shear.confining_pressure_kpa=100.000001"}), &err), 2);
  // A single state file must match its own label too.
  EXPECT_EQ(run_stage(options_for(write_single_state(dir, quick_specimen()), dir / "out.h5", {"shear.confining_pressure_kpa=20"}), &err),
            2);
  EXPECT_NE(err.find("100 kPa"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(dir / "out.h5"));
}

TEST(ShearStage, RefusesAFileThatIsNotAState) {
  const fs::path dir = fresh_dir();
  std::string err;
  const fs::path text = dir / "notes.h5";
  std::ofstream(text) << "not an HDF5 file\n";
  EXPECT_EQ(run_stage(options_for(text.string(), dir / "out.h5", {}), &err), 2);
  EXPECT_NE(err.find(text.string()), std::string::npos) << err;
  EXPECT_NE(err.find("not an HDF5 file"), std::string::npos) << err;

  // An artifact that holds a table but no particles.
  const std::string table = (dir / "table.h5").string();
  {
    io::ArtifactWriter writer(table, kTestProvenance);
    writer.write_table("/history", {"a"}, {{1.0}}, {"1"});
    writer.commit();
  }
  EXPECT_EQ(run_stage(options_for(table, dir / "out.h5", {}), &err), 2);
  EXPECT_NE(err.find("/particles/radius is missing"), std::string::npos) << err;

  EXPECT_EQ(run_stage(options_for((dir / "absent.h5").string(), dir / "out.h5", {}), &err), 2);
  EXPECT_NE(err.find("absent.h5"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(dir / "out.h5"));
}

TEST(ShearStage, AFailedOrStoppedRunLeavesAnExistingOutputAlone) {
  const fs::path dir = fresh_dir();
  const std::string in = write_single_state(dir, quick_specimen());
  const fs::path out = dir / "out.h5";
  std::ofstream(out) << "an earlier result\n";
  const std::string before = bytes_of(out);

  EXPECT_EQ(run_stage(options_for(in, out, {"shear.no_such_key=1"})), 2);
  EXPECT_EQ(bytes_of(out), before);

  stage::request_stop();
  const int code = run_stage(options_for(in, out, {"shear.strain_rate_per_s=29", "shear.final_axial_strain=0.01"}));
  stage::clear_stop_request();
  EXPECT_EQ(code, 3);
  EXPECT_EQ(bytes_of(out), before);
  // Nothing half-written is left beside it: the input, the old output, the checkpoint.
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"out.checkpoint.h5", "out.h5", "state.h5"}));
}

}  // namespace
}  // namespace triax
