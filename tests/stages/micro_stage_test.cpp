// triax-micro on hand-made artifacts: a pressed simple cubic block whose
// answers are known (coordination 6 everywhere, the walls' stress equal to
// the full contact tensor), a planted rattler, the side tables, the bytes
// of two runs, and bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "core/input_error.hpp"
#include "core/run_program.hpp"
#include "dem/linear_contact.hpp"
#include "io/hdf5.hpp"
#include "io/state_file.hpp"
#include "io/xdmf_check.hpp"
#include "stage/checkpoint_file.hpp"
#include "stage/micro_stage.hpp"
#include "stage/program.hpp"

namespace triax {
namespace {

namespace fs = std::filesystem;
using dem::Vec3;

constexpr double kR = 0.108e-3;

fs::path fresh_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir = fs::path(::testing::TempDir()) / "micro_stage_test" / info->name();
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string text_of(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A 4^3 simple cubic block pressed by the walls so that every contact
// carries one force f (see tests/analysis/lattice_test.cpp), plus one fine
// sphere in a cubic void that touches nothing: the planted rattler. The
// walls' stresses are those of the block at rest: 16 f / side^2.
dem::SystemState pressed_block(double* wall_stress) {
  const dem::Material m;
  const double k = m.stiffness_per_radius * kR, d_bb = 1e-3 * kR;
  const double f = dem::series_stiffness(k, k) * d_bb;
  const double d_w = f / dem::series_stiffness(k, m.wall_stiffness);
  const double spacing = 2 * kR - d_bb, side = 3 * spacing + 2 * (kR - d_w);
  dem::SystemState s;
  for (int z = 0; z < 4; ++z)
    for (int y = 0; y < 4; ++y)
      for (int x = 0; x < 4; ++x)
        s.particles.add(Vec3(x, y, z) * spacing + Vec3::Constant(kR - d_w), kR, dem::Fraction::coarse);
  s.particles.add(Vec3::Constant(kR - d_w + 0.5 * spacing), kR / 4, dem::Fraction::fine);
  s.walls = dem::make_box_walls(Vec3::Zero(), Vec3::Constant(side));
  *wall_stress = 16 * f / (side * side);
  for (int w = 0; w < dem::kWallCount; ++w) s.walls.normal_force[w] = 16 * f;
  s.material = m;
  return s;
}

const io::Provenance kProvenance{"micro_stage_test", "v0-test", "", {}};

// The block as a consolidation artifact (two pressures) and as a shear
// artifact (a state at 5 % and the peak).
struct Inputs {
  std::string consolidation, shear;
  double wall_stress = 0;
};
Inputs write_inputs(const fs::path& dir) {
  Inputs in;
  const dem::SystemState s = pressed_block(&in.wall_stress);
  in.consolidation = (dir / "consolidation.h5").string();
  {
    io::ArtifactWriter w(in.consolidation, kProvenance);
    io::write_state(w, "/states/20000", s, "consolidate", 20e3);
    io::write_state(w, "/states/10000", s, "consolidate", 10e3);
    w.commit();
  }
  in.shear = (dir / "shear.h5").string();
  {
    io::ArtifactWriter w(in.shear, kProvenance);
    w.write_table("/history", {"axial_strain"}, {{0.0}, {0.05}}, {"1"});
    io::write_state(w, "/states/axial_strain_0.05", s, "shear", 20e3);
    w.set_attribute("/states/axial_strain_0.05", "axial_strain", 0.05);
    io::write_state(w, "/states/peak", s, "shear", 20e3);
    w.set_attribute("/states/peak", "axial_strain", 0.03);
    w.commit();
  }
  return in;
}

stage::StageOptions options_for(std::vector<std::string> in, const fs::path& out, std::vector<std::string> sets = {}) {
  stage::StageOptions o;
  o.inputs = std::move(in);
  o.out = out.string();
  o.sets = std::move(sets);
  o.quiet = true;
  return o;
}

int run_stage(const stage::StageOptions& o, std::string* error_text = nullptr) {
  ::testing::internal::CaptureStderr();
  ::testing::internal::CaptureStdout();
  const int code = core::run_program("triax-micro", [&] { return stage::run_micro_stage(o); });
  const std::string err = ::testing::internal::GetCapturedStderr();
  (void)::testing::internal::GetCapturedStdout();
  if (error_text) *error_text = err;
  return code;
}

template <typename T>
std::vector<T> dataset(const std::string& path, const std::string& name, hid_t type) {
  const io::hdf5::Id f(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  const io::hdf5::Id d(io::hdf5::check(H5Dopen2(f.get(), name.c_str(), H5P_DEFAULT), "open " + name), H5Dclose);
  std::size_t n = 1;
  for (const auto e : io::hdf5::dataset_shape(d.get())) n *= e;
  std::vector<T> v(n);
  io::hdf5::read_all(d.get(), type, v.data());
  return v;
}

TEST(MicroStage, PressedBlockGivesItsKnownFabricAndStress) {
  const fs::path dir = fresh_dir();
  const Inputs in = write_inputs(dir);
  const std::string out = (dir / "micro.h5").string();
  ASSERT_EQ(run_stage(options_for({in.consolidation, in.shear}, out)), 0);

  // By pressure, then strain: the peak (3 %) before 5 %.
  const core::Table summary = io::read_table(out, "/summary");
  ASSERT_EQ(summary.rows.size(), 4u);
  const std::vector<std::string> groups = {"/states/0/10000", "/states/0/20000", "/states/1/peak",
                                           "/states/1/axial_strain_0.05"};
  const auto col = [&](const char* name) {
    return static_cast<std::size_t>(std::find(summary.columns.begin(), summary.columns.end(), name) -
                                    summary.columns.begin());
  };
  for (std::size_t r = 0; r < groups.size(); ++r) {
    const std::vector<double>& row = summary.rows[r];
    const std::string& g = groups[r];
    // The input's group: /states/0/10000 comes from /states/10000.
    EXPECT_EQ(io::read_string_attribute(out, g, "source_group"), "/states/" + g.substr(g.rfind('/') + 1));
    // 64 coarse with 6 contacts each, one fine with none: a rattler.
    const auto z = dataset<std::int32_t>(out, g + "/particles/coordination", H5T_NATIVE_INT32);
    const auto rattler = dataset<std::uint8_t>(out, g + "/particles/rattler", H5T_NATIVE_UINT8);
    ASSERT_EQ(z.size(), 65u);
    for (std::size_t p = 0; p < 64; ++p) EXPECT_EQ(z[p], 6);
    EXPECT_EQ(z[64], 0);
    EXPECT_EQ(rattler[64], 1);
    EXPECT_DOUBLE_EQ(row[col("rattler_fraction_fines")], 1.0);
    EXPECT_DOUBLE_EQ(row[col("rattler_fraction_coarse")], 0.0);
    EXPECT_DOUBLE_EQ(row[col("mechanical_coordination")], 6.0);
    EXPECT_NEAR(row[col("mean_coordination")], 6.0 * 64 / 65, 1e-12);
    EXPECT_GT(row[col("skeleton_void_ratio")], row[col("void_ratio")]);
    EXPECT_DOUBLE_EQ(io::read_double_attribute(out, g, "void_ratio"), row[col("void_ratio")]);
    // At rest the full contact tensor is the walls' stress.
    EXPECT_NEAR(row[col("p_contacts")], in.wall_stress, 1e-9 * in.wall_stress);
    EXPECT_NEAR(row[col("p")], in.wall_stress, 1e-9 * in.wall_stress);
    EXPECT_NEAR(row[col("stress_ratio_contacts")], 0.0, 1e-9);
    EXPECT_EQ(row[col("contacts_cc")], 3 * 16 * 3);
    EXPECT_EQ(row[col("contacts_walls")], 6 * 16);
    const auto total = dataset<double>(out, g + "/stress/total", H5T_NATIVE_DOUBLE);
    EXPECT_NEAR(total[0], in.wall_stress, 1e-9 * in.wall_stress);
    EXPECT_NEAR(total[4], in.wall_stress, 1e-9 * in.wall_stress);
    EXPECT_NEAR(total[1], 0.0, 1e-9 * in.wall_stress);
  }
  EXPECT_EQ(summary.rows[0][col("confining_pressure")], 10e3);
  EXPECT_TRUE(std::isnan(summary.rows[0][col("axial_strain")]));
  EXPECT_EQ(summary.rows[2][col("is_peak")], 1.0);
  EXPECT_EQ(summary.rows[2][col("axial_strain")], 0.03);
  EXPECT_EQ(summary.rows[3][col("input")], 1.0);

  // Side tables: the summary with a group column, the coordination
  // distribution (7 values 0..6 per state), and the ParaView description.
  std::istringstream csv(text_of(dir / "micro.summary.csv"));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line.rfind("group,input,confining_pressure,", 0), 0u) << line;
  std::getline(csv, line);
  EXPECT_EQ(line.rfind("/states/0/10000,0,10000,nan,0,65,64,1,", 0), 0u) << line;
  const std::string coordination = text_of(dir / "micro.coordination.csv");
  EXPECT_NE(coordination.find("\n/states/0/10000,0,0,1,1,0,1,"), std::string::npos) << coordination;
  EXPECT_NE(coordination.find("\n/states/1/peak,6,64,0,64,1,0,"), std::string::npos) << coordination;
  const std::string xdmf = text_of(dir / "micro.xdmf");
  EXPECT_NE(xdmf.find("micro.h5:/states/1/peak/particles/coordination"), std::string::npos);
  EXPECT_NE(xdmf.find("NumberOfElements=\"65\""), std::string::npos);
  // Per state a point cloud and its force chains (144 segments), every
  // reference resolving to a dataset of the declared shape and type.
  for (const std::string& g : groups) {
    const std::string name = g.substr(std::string("/states/").size());
    EXPECT_NE(xdmf.find("<Grid Name=\"" + name + " force chains\""), std::string::npos) << name;
  }
  EXPECT_NE(xdmf.find(R"(TopologyType="Polyline" NumberOfElements="144" NodesPerElement="2")"), std::string::npos);
  EXPECT_NE(xdmf.find("micro.h5:/states/1/peak/contacts/normal_force"), std::string::npos);
  const std::vector<std::string> problems = io::testing::xdmf_problems(dir / "micro.xdmf");
  EXPECT_TRUE(problems.empty()) << io::testing::xdmf_problem_text(problems);
}

// The force chains of the pressed block: every lattice bond once (3 axes x
// 16 rows x 3 bonds), each pressed by the same f = k_s delta (the series
// stiffness of two equal spheres at the block's overlap), the force on j
// along +axis since j is i's neighbour up the axis; the planted fine
// touches nothing, so every contact is coarse-coarse.
TEST(MicroStage, ForceChainsAreTheTouchingPairsWithTheirForces) {
  const fs::path dir = fresh_dir();
  const Inputs in = write_inputs(dir);
  const std::string out = (dir / "micro.h5").string();
  ASSERT_EQ(run_stage(options_for({in.consolidation}, out)), 0);
  const dem::Material m;
  const double k = m.stiffness_per_radius * kR;
  const double f = dem::series_stiffness(k, k) * 1e-3 * kR;
  const std::string g = "/states/0/10000/contacts";
  const auto pairs = dataset<std::int32_t>(out, g + "/pairs", H5T_NATIVE_INT32);
  const auto normal = dataset<double>(out, g + "/normal_force", H5T_NATIVE_DOUBLE);
  const auto force = dataset<double>(out, g + "/force", H5T_NATIVE_DOUBLE);
  const auto kind = dataset<std::uint8_t>(out, g + "/kind", H5T_NATIVE_UINT8);
  const std::size_t contacts = 3 * 16 * 3;
  ASSERT_EQ(pairs.size(), 2 * contacts);
  ASSERT_EQ(normal.size(), contacts);
  ASSERT_EQ(force.size(), 3 * contacts);
  ASSERT_EQ(kind.size(), contacts);
  std::vector<int> bonds(64, 0);
  for (std::size_t c = 0; c < contacts; ++c) {
    const std::int32_t i = pairs[2 * c], j = pairs[2 * c + 1];
    ASSERT_LT(i, j);
    ASSERT_LT(j, 64);  // never the fine (index 64)
    ++bonds[static_cast<std::size_t>(i)];
    ++bonds[static_cast<std::size_t>(j)];
    // Neighbours up x, y or z differ by 1, 4 or 16 in the lattice's order.
    const int axis = j - i == 1 ? 0 : j - i == 4 ? 1 : 2;
    EXPECT_TRUE(j - i == 1 || j - i == 4 || j - i == 16) << i << " " << j;
    EXPECT_NEAR(normal[c], f, 1e-9 * f);
    for (int a = 0; a < 3; ++a)
      EXPECT_NEAR(force[3 * c + static_cast<std::size_t>(a)], a == axis ? f : 0.0, 1e-9 * f) << c;
    EXPECT_EQ(kind[c], 0);
  }
  for (std::size_t p = 0; p < 64; ++p) EXPECT_EQ(bonds[p], 6 - (p % 4 == 0) - (p % 4 == 3) - (p / 4 % 4 == 0) -
                                                             (p / 4 % 4 == 3) - (p / 16 == 0) - (p / 16 == 3))
                                          << p;
}

// A state whose spheres touch nothing: empty contact datasets, and an XDMF
// without the force-chain grid (xdmf.hpp: zero-sized items are left out)
// that is still valid.
TEST(MicroStage, AStateWithoutContactsHasNoForceChainGrid) {
  const fs::path dir = fresh_dir();
  dem::SystemState s;
  s.particles.add(Vec3::Constant(2 * kR), kR, dem::Fraction::coarse);
  s.particles.add(Vec3::Constant(5 * kR), kR, dem::Fraction::coarse);
  s.walls = dem::make_box_walls(Vec3::Zero(), Vec3::Constant(8 * kR));
  const std::string state = (dir / "apart.h5").string();
  {
    io::ArtifactWriter w(state, kProvenance);
    io::write_state(w, "/", s, "pack", 10e3);
    w.commit();
  }
  const std::string out = (dir / "micro.h5").string();
  ASSERT_EQ(run_stage(options_for({state}, out)), 0);
  EXPECT_TRUE(dataset<std::int32_t>(out, "/states/0/root/contacts/pairs", H5T_NATIVE_INT32).empty());
  EXPECT_TRUE(dataset<double>(out, "/states/0/root/contacts/normal_force", H5T_NATIVE_DOUBLE).empty());
  const std::string xdmf = text_of(dir / "micro.xdmf");
  EXPECT_EQ(xdmf.find("force chains"), std::string::npos) << xdmf;
  EXPECT_NE(xdmf.find("<Grid Name=\"0/root\""), std::string::npos) << xdmf;
  const std::vector<std::string> problems = io::testing::xdmf_problems(dir / "micro.xdmf");
  EXPECT_TRUE(problems.empty()) << io::testing::xdmf_problem_text(problems);
}

TEST(MicroStage, IterativeRuleAndThresholdAreKeys) {
  const fs::path dir = fresh_dir();
  const Inputs in = write_inputs(dir);
  const std::string out = (dir / "micro.h5").string();
  // With 7 contacts required everybody is a rattler.
  ASSERT_EQ(run_stage(options_for({in.consolidation}, out, {"micro.rattler_min_contacts=7", "micro.rattler_iterative=true"})), 0);
  const core::Table summary = io::read_table(out, "/summary");
  const auto c = static_cast<std::size_t>(std::find(summary.columns.begin(), summary.columns.end(), "rattler_fraction") -
                                          summary.columns.begin());
  EXPECT_DOUBLE_EQ(summary.rows[0][c], 1.0);
  EXPECT_EQ(io::read_double_attribute(out, "/", "rattler_min_contacts"), 7.0);
}

TEST(MicroStage, TwoRunsGiveTheSameBytes) {
  const fs::path dir = fresh_dir();
  const Inputs in = write_inputs(dir);
  ASSERT_EQ(run_stage(options_for({in.consolidation, in.shear}, dir / "a.h5")), 0);
  ASSERT_EQ(run_stage(options_for({in.consolidation, in.shear}, dir / "b.h5")), 0);
  EXPECT_EQ(text_of(dir / "a.h5"), text_of(dir / "b.h5"));
  EXPECT_EQ(text_of(dir / "a.summary.csv"), text_of(dir / "b.summary.csv"));
  // The XDMF names its own artifact, so a.xdmf and b.xdmf differ only there.
  std::string a = text_of(dir / "a.xdmf"), b = text_of(dir / "b.xdmf");
  for (std::size_t at; (at = b.find("b.h5:")) != std::string::npos;) b.replace(at, 5, "a.h5:");
  EXPECT_EQ(a, b);
}

TEST(MicroStage, BadInputIsRefusedByNameAndLeavesAnExistingOutputAlone) {
  const fs::path dir = fresh_dir();
  const Inputs in = write_inputs(dir);
  const fs::path out = dir / "micro.h5";
  ASSERT_EQ(run_stage(options_for({in.consolidation}, out)), 0);
  const std::string before = text_of(out);

  std::string error;
  EXPECT_EQ(run_stage(options_for({in.consolidation}, out, {"micro.rattler_count=3"}), &error), 2);
  EXPECT_NE(error.find("micro.rattler_count"), std::string::npos) << error;
  EXPECT_EQ(run_stage(options_for({in.consolidation}, out, {"micro.rattler_min_contacts=-1"}), &error), 2);
  EXPECT_NE(error.find("micro.rattler_min_contacts"), std::string::npos) << error;
  EXPECT_NE(error.find("[0, 64]"), std::string::npos) << error;

  const std::string not_a_state = (dir / "table.h5").string();
  {
    io::ArtifactWriter w(not_a_state, kProvenance);
    w.write_table("/history", {"x"}, {{1.0}}, {"1"});
    w.commit();
  }
  EXPECT_EQ(run_stage(options_for({in.consolidation, not_a_state}, out), &error), 2);
  EXPECT_NE(error.find("table.h5"), std::string::npos) << error;
  EXPECT_NE(error.find("not a specimen state"), std::string::npos) << error;
  EXPECT_EQ(run_stage(options_for({}, out), &error), 2);
  EXPECT_EQ(text_of(out), before);
}

}  // namespace
}  // namespace triax
