#include "io/state_file.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "core/input_error.hpp"
#include "dem/system.hpp"
#include "io/hdf5.hpp"
#include "test_support.hpp"

namespace triax::io {
namespace {

using testing::error_of;

namespace fs = std::filesystem;
using dem::Vec3;

class StateFileTest : public testing::FreshDirTest {};


std::string bytes_of(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

const Provenance kProvenance{"triax-test", "v0-test", "pack:\n  pressure_kpa: 10\n", {"xxh64:0123", "xxh64:4567"}};

// A jittered cubic lattice of slightly overlapping coarse spheres with some
// fines in its gaps, random velocities and spins, servo walls on z: after
// a few steps there are velocities, wall forces and shear history.
dem::System random_system(std::uint64_t seed) {
  constexpr double r0 = 0.108e-3;
  constexpr int n = 5;
  std::mt19937_64 rng(seed);
  const auto u = [&] { return static_cast<double>(rng() >> 11) * 0x1.0p-53 - 0.5; };  // [-0.5, 0.5)
  dem::ParticleSet ps;
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        const Vec3 site = Vec3(x, y, z) * 2.0 * r0 + Vec3::Constant(r0);
        ps.add(site + 0.02 * r0 * Vec3(u(), u(), u()), r0 * (1.0 + 0.06 * u()), dem::Fraction::coarse);
        if (x < n - 1 && y < n - 1 && z < n - 1)  // a fine particle in the lattice's hole
          ps.add(site + Vec3::Constant(r0) + 0.05 * r0 * Vec3(u(), u(), u()), 0.45 * r0, dem::Fraction::fine);
      }
  for (std::size_t p = 0; p < ps.size(); ++p) {
    ps.velocity[p] = 0.05 * Vec3(u(), u(), u());
    ps.angular_velocity[p] = 500.0 * Vec3(u(), u(), u());
  }
  dem::Walls walls = dem::make_box_walls(Vec3::Constant(-0.01 * r0), Vec3::Constant(2.0 * n * r0 + 0.01 * r0));
  for (int w = 4; w < 6; ++w) walls.control[w] = {true, 1.0e4, 0.5, 0.01};
  return dem::System(ps, walls, dem::Material{}, dem::Numerics{});
}

bool same_bits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

// Count of components that differ in their bits.
int differing(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  if (a.size() != b.size()) return -1;
  int count = 0;
  for (std::size_t k = 0; k < a.size(); ++k)
    for (int d = 0; d < 3; ++d) count += !same_bits(a[k][d], b[k][d]);
  return count;
}

template <typename Array>
bool same_doubles(const Array& a, const Array& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t k = 0; k < a.size(); ++k)
    if (!same_bits(a[k], b[k])) return false;
  return true;
}

void expect_identical(const dem::SystemState& a, const dem::SystemState& b) {
  EXPECT_EQ(differing(a.particles.position, b.particles.position), 0);
  EXPECT_EQ(differing(a.particles.velocity, b.particles.velocity), 0);
  EXPECT_EQ(differing(a.particles.angular_velocity, b.particles.angular_velocity), 0);
  EXPECT_TRUE(same_doubles(a.particles.radius, b.particles.radius));
  EXPECT_EQ(a.particles.fraction, b.particles.fraction);
  EXPECT_EQ(a.particles.id, b.particles.id);
  EXPECT_TRUE(same_doubles(a.walls.position, b.walls.position));
  EXPECT_TRUE(same_doubles(a.walls.velocity, b.walls.velocity));
  EXPECT_TRUE(same_doubles(a.walls.normal_force, b.walls.normal_force));
  EXPECT_TRUE(same_doubles(a.walls.contact_stiffness, b.walls.contact_stiffness));
  EXPECT_EQ(a.walls.contact_count, b.walls.contact_count);
  for (int w = 0; w < dem::kWallCount; ++w) {
    const dem::WallControl &x = a.walls.control[w], &y = b.walls.control[w];
    EXPECT_EQ(x.servo, y.servo) << "wall " << w;
    EXPECT_TRUE(same_bits(x.target_stress, y.target_stress) && same_bits(x.gain_factor, y.gain_factor) &&
                same_bits(x.max_speed, y.max_speed))
        << "wall " << w;
  }
  const dem::Material &ma = a.material, &mb = b.material;
  EXPECT_TRUE(same_bits(ma.density, mb.density) && same_bits(ma.stiffness_per_radius, mb.stiffness_per_radius) &&
              same_bits(ma.wall_stiffness, mb.wall_stiffness) && same_bits(ma.friction, mb.friction) &&
              same_bits(ma.damping, mb.damping));
  const dem::Numerics &na = a.numerics, &nb = b.numerics;
  EXPECT_TRUE(same_bits(na.timestep_safety, nb.timestep_safety) && same_bits(na.density_scale, nb.density_scale) &&
              same_bits(na.neighbour_skin, nb.neighbour_skin));
  EXPECT_EQ(a.history_pairs, b.history_pairs);
  EXPECT_EQ(differing(a.history_shear_force, b.history_shear_force), 0);
  EXPECT_TRUE(same_bits(a.time, b.time));
  EXPECT_EQ(a.step, b.step);
}

// A state written to `path` at "/" by a committed writer.
void write_state_file(const std::string& path, const dem::SystemState& state) {
  ArtifactWriter writer(path, kProvenance);
  io::write_state(writer, "/", state, "pack", 1.0e4);
  writer.commit();
}

// Open a committed file to damage it, as another tool might have.
hdf5::Id open_for_editing(const std::string& path) {
  return hdf5::Id(hdf5::check(H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), "open"), H5Fclose);
}

TEST_F(StateFileTest, StateReadBackContinuesBitwiseAsIfNeverWritten) {
  dem::System original = random_system(42);
  original.run(50);
  const dem::SystemState state = original.state();
  ASSERT_GT(state.history_pairs.size(), 10u);
  ASSERT_GT(state.walls.normal_force[4], 0.0);
  int sliding = 0;
  for (const Vec3& f : state.history_shear_force) sliding += f != Vec3::Zero();
  ASSERT_GT(sliding, 0) << "no shear history to carry";

  write_state_file(file("state.h5"), state);
  const dem::SystemState back = read_state(file("state.h5"));
  expect_identical(state, back);

  dem::System restarted(back);
  original.run(100);
  restarted.run(100);
  EXPECT_EQ(differing(original.particles().position, restarted.particles().position), 0);
  EXPECT_EQ(differing(original.particles().velocity, restarted.particles().velocity), 0);
  EXPECT_TRUE(same_doubles(original.walls().position, restarted.walls().position));
}

TEST_F(StateFileTest, StatesInNamedGroupsRoundTrip) {
  dem::System a = random_system(1), b = random_system(2);
  a.run(20);
  b.run(30);
  {
    ArtifactWriter writer(file("consolidation.h5"), kProvenance);
    io::write_state(writer, "/states/20000", a.state(), "consolidate", 2.0e4);
    io::write_state(writer, "/states/100000", b.state(), "consolidate", 1.0e5);
    writer.commit();
  }
  expect_identical(read_state(file("consolidation.h5"), "/states/20000"), a.state());
  expect_identical(read_state(file("consolidation.h5"), "/states/100000/"), b.state());
  const StateLabel label = read_state_label(file("consolidation.h5"), "/states/100000");
  EXPECT_EQ(label.stage, "consolidate");
  EXPECT_EQ(label.confining_pressure, 1.0e5);
  // Name order, not numeric order.
  EXPECT_EQ(list_groups(file("consolidation.h5"), "/states"), (std::vector<std::string>{"100000", "20000"}));
  EXPECT_EQ(list_groups(file("consolidation.h5"), "/"), std::vector<std::string>{"states"});
  EXPECT_NE(error_of([&] { list_groups(file("consolidation.h5"), "/nothing"); }).find("group /nothing is missing"),
            std::string::npos);
}

TEST_F(StateFileTest, EmptyContactListRoundTrips) {
  dem::ParticleSet ps;
  ps.add(Vec3(1, 1, 1), 0.1, dem::Fraction::fine);
  ps.add(Vec3(2, 2, 2), 0.2, dem::Fraction::coarse);
  const dem::System system(ps, dem::make_box_walls(Vec3::Zero(), Vec3::Constant(3)), dem::Material{},
                           dem::Numerics{});
  const dem::SystemState state = system.state();
  ASSERT_TRUE(state.history_pairs.empty());
  write_state_file(file("empty.h5"), state);
  expect_identical(read_state(file("empty.h5")), state);
}

// Everything an artifact can hold, written in one fixed order.
void write_full_artifact(const std::string& path, const dem::SystemState& state) {
  ArtifactWriter writer(path, kProvenance);
  io::write_state(writer, "/", state, "pack", 1.0e4);
  io::write_state(writer, "/states/10000", state, "consolidate", 1.0e4);
  writer.write_table("/history", {"time", "axial_strain"}, {{0.0, 0.0}, {1e-3, 2e-4}, {2e-3, 4e-4}}, {"s", "1"});
  writer.set_attribute("/history", "peak_stress_ratio", 1.25);
  writer.set_attribute("/history", "tests", std::int64_t{3});
  writer.set_attribute("/", "note", "reproducible");
  writer.commit();
}

TEST_F(StateFileTest, SameContentGivesIdenticalBytes) {
  dem::System system = random_system(7);
  system.run(50);
  const dem::SystemState state = system.state();
  write_full_artifact(file("a.h5"), state);
  // Past a second boundary: a modification time anywhere would now differ.
  std::this_thread::sleep_for(std::chrono::milliseconds(1100));
  write_full_artifact(file("b.h5"), state);
  const std::string a = bytes_of(file("a.h5")), b = bytes_of(file("b.h5"));
  ASSERT_GT(a.size(), 10000u);
  EXPECT_TRUE(a == b) << "files differ (" << a.size() << " and " << b.size() << " bytes)";
}

TEST_F(StateFileTest, ProvenanceTablesAndAttributesAreWhereScriptsLookForThem) {
  dem::System system = random_system(3);
  write_full_artifact(file("a.h5"), system.state());
  const hdf5::Id f = open_for_editing(file("a.h5"));
  EXPECT_EQ(hdf5::read_string_attribute(f.get(), "program"), "triax-test");
  EXPECT_EQ(hdf5::read_string_attribute(f.get(), "program_version"), "v0-test");
  EXPECT_EQ(hdf5::read_string_attribute(f.get(), "parameters"), kProvenance.parameters_yaml);
  EXPECT_EQ(hdf5::read_string_attribute(f.get(), "stage"), "pack");
  EXPECT_EQ(hdf5::read_string_attribute(f.get(), "note"), "reproducible");
  {  // inputs: a fixed-length string array, one per input hash
    const hdf5::Id a(hdf5::check(H5Aopen(f.get(), "inputs", H5P_DEFAULT), "open"), H5Aclose);
    const hdf5::Id type(H5Aget_type(a.get()), H5Tclose);
    const hdf5::Id space(H5Aget_space(a.get()), H5Sclose);
    ASSERT_EQ(H5Sget_simple_extent_npoints(space.get()), 2);
    const std::size_t width = H5Tget_size(type.get());
    std::vector<char> buffer(2 * width);
    hdf5::check(H5Aread(a.get(), type.get(), buffer.data()), "read");
    EXPECT_EQ(std::string(buffer.data(), width), "xxh64:0123");
    EXPECT_EQ(std::string(buffer.data() + width, width), "xxh64:4567");
  }
  const hdf5::Id history(H5Gopen2(f.get(), "/history", H5P_DEFAULT), H5Gclose);
  EXPECT_EQ(hdf5::read_double_attribute(history.get(), "peak_stress_ratio"), 1.25);
  EXPECT_EQ(hdf5::read_uint64_attribute(history.get(), "tests"), 3u);
  const hdf5::Id strain(H5Dopen2(f.get(), "/history/axial_strain", H5P_DEFAULT), H5Dclose);
  EXPECT_EQ(hdf5::dataset_shape(strain.get()), std::vector<hsize_t>{3});
  std::vector<double> values(3);
  hdf5::read_all(strain.get(), H5T_NATIVE_DOUBLE, values.data());
  EXPECT_EQ(values, (std::vector<double>{0.0, 2e-4, 4e-4}));
  EXPECT_EQ(hdf5::read_string_attribute(strain.get(), "units"), "1");
  const hdf5::Id stress(H5Dopen2(f.get(), "/walls/stress", H5P_DEFAULT), H5Dclose);
  EXPECT_EQ(hdf5::read_string_attribute(stress.get(), "units"), "Pa");
}

TEST_F(StateFileTest, WallStressIsNormalForceOverCurrentArea) {
  dem::System system = random_system(5);
  system.run(30);
  write_state_file(file("s.h5"), system.state());
  const hdf5::Id f = open_for_editing(file("s.h5"));
  const hdf5::Id stress(H5Dopen2(f.get(), "/walls/stress", H5P_DEFAULT), H5Dclose);
  std::vector<double> values(6);
  hdf5::read_all(stress.get(), H5T_NATIVE_DOUBLE, values.data());
  for (int w = 0; w < 6; ++w) EXPECT_EQ(values[w], system.walls().stress(w)) << "wall " << w;
  EXPECT_GT(values[4], 0.0);
}

TEST_F(StateFileTest, AFailedRunNeverClobbersTheExistingFile) {
  const std::string path = file("out.h5");
  std::ofstream(path) << "previous result";
  try {
    ArtifactWriter writer(path, kProvenance);
    io::write_state(writer, "/", random_system(1).state(), "pack", 1.0e4);
    throw std::runtime_error("the run fails before commit");
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(bytes_of(path), "previous result");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1) << "temporary file left";

  ArtifactWriter writer(path, kProvenance);
  io::write_state(writer, "/", random_system(1).state(), "pack", 1.0e4);
  writer.commit();
  EXPECT_NO_THROW(read_state(path));
  EXPECT_THROW(writer.set_attribute("/", "late", 1.0), std::logic_error);
}

TEST_F(StateFileTest, WriterRefusesMalformedTablesAndStates) {
  ArtifactWriter writer(file("t.h5"), kProvenance);
  EXPECT_THROW(writer.write_table("/t", {"a", "b"}, {{1.0}}, {"1", "1"}), std::invalid_argument);
  EXPECT_THROW(writer.write_table("/t", {"a", "a"}, {}, {"1", "1"}), std::invalid_argument);
  EXPECT_THROW(writer.write_table("/t", {"a"}, {}, {}), std::invalid_argument);
  dem::SystemState state = random_system(1).state();
  state.history_pairs = {{3, 1}};
  state.history_shear_force = {Vec3::Zero()};
  EXPECT_THROW(io::write_state(writer, "/", state, "pack", 0.0), std::invalid_argument);
  // An HDF5 failure names the file: the table's group already exists as a dataset.
  writer.write_table("/t", {"a"}, {{1.0}}, {"1"});
  try {
    writer.write_table("/t/a", {"b"}, {{1.0}}, {"1"});
    FAIL() << "no error";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find(file("t.h5")), std::string::npos) << error.what();
  }
}

TEST_F(StateFileTest, TextFileIsNotAState) {
  const std::string path = file("state.h5");
  std::ofstream(path) << "x,y,z,r\n0,0,0,1\n";
  EXPECT_EQ(error_of([&] { read_state(path); }), path + ": not an HDF5 file");
}

TEST_F(StateFileTest, MissingFileIsNamed) {
  EXPECT_EQ(error_of([&] { read_state(file("absent.h5")); }), file("absent.h5") + ": no such file");
}

TEST_F(StateFileTest, TruncatedFileIsNamed) {
  const std::string path = file("state.h5");
  write_state_file(path, random_system(1).state());
  fs::resize_file(path, fs::file_size(path) / 2);  // an interrupted copy
  const std::string message = error_of([&] { read_state(path); });
  EXPECT_EQ(message.rfind(path + ": ", 0), 0u) << message;
  EXPECT_NE(message.find("truncated"), std::string::npos) << message;
}

TEST_F(StateFileTest, MissingDatasetsAttributesAndGroupsAreNamed) {
  const std::string path = file("state.h5");
  write_state_file(path, random_system(1).state());
  EXPECT_EQ(error_of([&] { read_state(path, "/states/7"); }), path + ": group /states/7 is missing");
  {
    const hdf5::Id f = open_for_editing(path);
    hdf5::check(H5Adelete(f.get(), "friction"), "delete");
  }
  EXPECT_EQ(error_of([&] { read_state(path); }), path + ": attribute friction of / is missing: not a specimen state");
  {
    const hdf5::Id f = open_for_editing(path);
    hdf5::check(H5Ldelete(f.get(), "/particles/radius", H5P_DEFAULT), "delete");
  }
  EXPECT_EQ(error_of([&] { read_state(path); }), path + ": /particles/radius is missing: not a specimen state");
}

TEST_F(StateFileTest, IdsTravelWithTheParticlesAndOlderStatesNumberByIndex) {
  const std::string path = file("state.h5");
  dem::SystemState state = random_system(1).state();
  const auto n = static_cast<std::int64_t>(state.particles.size());
  for (std::int64_t p = 0; p < n; ++p) state.particles.id[p] = 7 * (n - p);  // any unique ids
  write_state_file(path, state);
  EXPECT_EQ(read_state(path).particles.id, state.particles.id);
  {
    const hdf5::Id f = open_for_editing(path);
    hdf5::check(H5Ldelete(f.get(), "/particles/id", H5P_DEFAULT), "delete");  // as written before ids
  }
  const std::vector<std::int64_t> by_index = read_state(path).particles.id;
  ASSERT_EQ(by_index.size(), static_cast<std::size_t>(n));
  for (std::int64_t p = 0; p < n; ++p) EXPECT_EQ(by_index[p], p);
}

TEST_F(StateFileTest, RepeatedOrNegativeIdsAreNamed) {
  const std::string path = file("state.h5");
  dem::SystemState state = random_system(1).state();
  std::vector<std::int64_t> ids = state.particles.id;
  const auto rewrite_ids = [&](const std::vector<std::int64_t>& with) {
    const hdf5::Id f = open_for_editing(path);
    hdf5::check(H5Ldelete(f.get(), "/particles/id", H5P_DEFAULT), "delete");
    const hdf5::Id particles(H5Gopen2(f.get(), "/particles", H5P_DEFAULT), H5Gclose);
    hdf5::write_int64s(particles.get(), "id", {with.size()}, with.data(), "1");
  };
  write_state_file(path, state);
  ids[3] = ids[5];
  rewrite_ids(ids);
  EXPECT_EQ(error_of([&] { read_state(path); }),
            path + ": /particles/id gives id 5 to two particles; ids must be unique");
  ids[3] = -2;
  rewrite_ids(ids);
  EXPECT_EQ(error_of([&] { read_state(path); }),
            path + ": /particles/id holds -2, outside the allowed range [0, 2^63)");
}

TEST_F(StateFileTest, MismatchedLengthsAreNamed) {
  const std::string path = file("state.h5");
  const dem::SystemState state = random_system(1).state();
  const hsize_t n = state.particles.size();
  write_state_file(path, state);
  {
    const hdf5::Id f = open_for_editing(path);
    hdf5::check(H5Ldelete(f.get(), "/particles/velocity", H5P_DEFAULT), "delete");
    const std::vector<double> longer(3 * (n + 1), 0.0);
    const hdf5::Id particles(H5Gopen2(f.get(), "/particles", H5P_DEFAULT), H5Gclose);
    hdf5::write_doubles(particles.get(), "velocity", {n + 1, 3}, longer.data(), "m/s");
  }
  const std::string N = std::to_string(n);
  EXPECT_EQ(error_of([&] { read_state(path); }),
            path + ": /particles/velocity has shape [" + std::to_string(n + 1) + ", 3], expected [" + N +
                ", 3] (one row per particle of /particles/radius)");
}

TEST_F(StateFileTest, BadContactHistoryIsNamed) {
  const std::string path = file("state.h5");
  write_state_file(path, random_system(1).state());
  {
    const hdf5::Id f = open_for_editing(path);
    const hdf5::Id contacts(H5Gopen2(f.get(), "/contacts", H5P_DEFAULT), H5Gclose);
    hdf5::check(H5Ldelete(contacts.get(), "pairs", H5P_DEFAULT), "delete");
    hdf5::check(H5Ldelete(contacts.get(), "shear_force", H5P_DEFAULT), "delete");
    const std::vector<std::int64_t> unsorted{2, 5, 1, 3};
    const std::vector<double> forces(6, 0.0);
    hdf5::write_int64s(contacts.get(), "pairs", {2, 2}, unsorted.data(), "1");
    hdf5::write_doubles(contacts.get(), "shear_force", {2, 3}, forces.data(), "N");
  }
  EXPECT_EQ(error_of([&] { read_state(path); }), path + ": /contacts/pairs must be unique and sorted by (i, j)");
  {
    const hdf5::Id f = open_for_editing(path);
    hdf5::check(H5Ldelete(f.get(), "/contacts/pairs", H5P_DEFAULT), "delete");
    const std::vector<double> as_floats{1.0, 2.0, 3.0, 4.0};
    const hdf5::Id contacts(H5Gopen2(f.get(), "/contacts", H5P_DEFAULT), H5Gclose);
    hdf5::write_doubles(contacts.get(), "pairs", {2, 2}, as_floats.data(), "1");
  }
  EXPECT_EQ(error_of([&] { read_state(path); }), path + ": /contacts/pairs must hold integers");
}

TEST_F(StateFileTest, PublicTableAloneIsReadWithDefaults) {
  // A state written by another tool to INTERFACES.md's table only.
  const std::string path = file("state.h5");
  dem::System system = random_system(9);
  system.run(10);
  const dem::SystemState state = system.state();
  write_state_file(path, state);
  {
    const hdf5::Id f = open_for_editing(path);
    for (const char* name : {"velocity", "normal_force", "contact_stiffness", "contact_count", "servo",
                             "target_stress", "gain_factor", "max_speed"})
      hdf5::check(H5Ldelete(f.get(), (std::string("/walls/") + name).c_str(), H5P_DEFAULT), name);
    for (const char* name : {"time", "step", "density", "damping", "density_scale"})
      hdf5::check(H5Adelete(f.get(), name), name);
  }
  const dem::SystemState back = read_state(path);
  EXPECT_EQ(differing(back.particles.position, state.particles.position), 0);
  EXPECT_FALSE(back.walls.control[4].servo);
  EXPECT_EQ(back.material.density, dem::Material{}.density);
  EXPECT_EQ(back.step, 0u);
  // The normal force comes back from the stress (one multiply and divide: ulps).
  EXPECT_NEAR(back.walls.normal_force[4], state.walls.normal_force[4], 1e-12 * state.walls.normal_force[4]);
  EXPECT_NO_THROW(dem::System{back});
}

TEST_F(StateFileTest, ParticleOrderIsWrittenOnlyWhenNotTheDefault) {
  dem::System system = random_system(6);
  dem::SystemState state = system.state();
  const std::string z = file("z.h5"), slabs = file("slabs.h5");
  write_state_file(z, state);
  EXPECT_FALSE(has_attribute(z, "/", "particle_order"));  // the bytes of states made before it
  EXPECT_EQ(read_state(z).numerics.particle_order, dem::ParticleOrder::z_curve);
  state.numerics.particle_order = dem::ParticleOrder::slabs;
  write_state_file(slabs, state);
  EXPECT_EQ(read_string_attribute(slabs, "/", "particle_order"), "slabs");
  EXPECT_EQ(read_state(slabs).numerics.particle_order, dem::ParticleOrder::slabs);
}

TEST_F(StateFileTest, StiffnessReadingIsWrittenOnlyWhenNotTheDefault) {
  dem::System system = random_system(5);
  dem::SystemState state = system.state();
  const std::string ball = file("ball.h5"), contact = file("contact.h5"), bad = file("bad.h5");
  write_state_file(ball, state);
  EXPECT_FALSE(has_attribute(ball, "/", "stiffness_reading"));  // the bytes of states made before it
  EXPECT_EQ(read_state(ball).material.stiffness_reading, dem::StiffnessReading::ball_property);

  state.material.stiffness_reading = dem::StiffnessReading::contact_property;
  write_state_file(contact, state);
  EXPECT_EQ(read_string_attribute(contact, "/", "stiffness_reading"), "contact_property");
  EXPECT_EQ(read_state(contact).material.stiffness_reading, dem::StiffnessReading::contact_property);

  write_state_file(bad, state);
  {
    const hdf5::Id f = open_for_editing(bad);
    hdf5::check(H5Adelete(f.get(), "stiffness_reading"), "delete");
    hdf5::write_attribute(f.get(), "stiffness_reading", std::string("per_ball"));
  }
  const std::string message = error_of([&] { read_state(bad); });
  EXPECT_NE(message.find(bad), std::string::npos) << message;
  EXPECT_NE(message.find("'per_ball'; expected ball_property or contact_property"), std::string::npos) << message;
}

TEST_F(StateFileTest, DatasetsAndAttributesRoundTrip) {
  const std::string path = file("datasets.h5");
  {
    ArtifactWriter writer(path, kProvenance);
    writer.write_doubles("/a/b/values", {2, 3}, {1, 2, 3, 4, 5, 6}, "Pa");
    writer.write_int32s("/a/count", {3}, {7, -1, 9}, "1");
    writer.write_uint8s("/flags", {2}, {0, 1}, "1");
    writer.create_group("/empty/group");
    writer.set_attribute("/a", "ratio", 0.25);
    writer.set_attribute("/a", "label", "peak");
    EXPECT_THROW(writer.write_doubles("/a/bad", {2, 2}, {1, 2, 3}, "m"), std::invalid_argument);
    writer.commit();
  }
  EXPECT_DOUBLE_EQ(read_double_attribute(path, "/a", "ratio"), 0.25);
  EXPECT_EQ(read_string_attribute(path, "/a", "label"), "peak");
  EXPECT_TRUE(has_attribute(path, "/a", "ratio"));
  EXPECT_FALSE(has_attribute(path, "/a", "nothing"));
  EXPECT_NE(error_of([&] { read_double_attribute(path, "/a", "nothing"); }).find("attribute nothing of group /a is missing"),
            std::string::npos);
  EXPECT_NE(error_of([&] { read_double_attribute(path, "/nowhere", "ratio"); }).find("/nowhere"), std::string::npos);

  const hdf5::Id f(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  const hdf5::Id values(H5Dopen2(f.get(), "/a/b/values", H5P_DEFAULT), H5Dclose);
  EXPECT_EQ(hdf5::dataset_shape(values.get()), (std::vector<hsize_t>{2, 3}));
  std::vector<double> v(6);
  hdf5::read_all(values.get(), H5T_NATIVE_DOUBLE, v.data());
  EXPECT_EQ(v, (std::vector<double>{1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(hdf5::read_string_attribute(values.get(), "units"), "Pa");
  const hdf5::Id count(H5Dopen2(f.get(), "/a/count", H5P_DEFAULT), H5Dclose);
  std::vector<std::int32_t> c(3);
  hdf5::read_all(count.get(), H5T_NATIVE_INT32, c.data());
  EXPECT_EQ(c, (std::vector<std::int32_t>{7, -1, 9}));
  EXPECT_TRUE(hdf5::exists(f.get(), "/empty/group"));
  EXPECT_TRUE(hdf5::exists(f.get(), "/flags"));
}

}  // namespace
}  // namespace triax::io
