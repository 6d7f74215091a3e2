#include "stage/checkpoint_file.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "core/input_error.hpp"
#include "dem/system.hpp"
#include "io/hdf5.hpp"
#include "io/state_file.hpp"
#include "io/test_support.hpp"

namespace triax::stage {
namespace {

// The files these runs write and read back are io's.
using namespace triax::io;

using io::testing::error_of;

namespace fs = std::filesystem;
using dem::Vec3;
using protocols::ProtocolCheckpoint;
using core::Table;

class CheckpointFileTest : public testing::FreshDirTest {};


const Provenance kProvenance{"triax-shear", "v0-test", "shear:\n  strain_rate_per_s: 1\n", {"00ab", "cd12"}};

// Overlapping spheres with random motion and servo walls on z: after a few
// steps every part of a SystemState (history, wall forces) is non-trivial.
dem::SystemState stepped_state(std::uint64_t seed, int steps) {
  constexpr double r0 = 0.108e-3;
  std::mt19937_64 rng(seed);
  const auto u = [&] { return static_cast<double>(rng() >> 11) * 0x1.0p-53 - 0.5; };
  dem::ParticleSet ps;
  for (int z = 0; z < 3; ++z)
    for (int y = 0; y < 3; ++y)
      for (int x = 0; x < 3; ++x) {
        ps.add(Vec3(x, y, z) * 1.98 * r0 + Vec3::Constant(r0), r0 * (1.0 + 0.04 * u()),
               (x + y + z) % 2 ? dem::Fraction::fine : dem::Fraction::coarse);
        ps.velocity.back() = 0.05 * Vec3(u(), u(), u());
        ps.angular_velocity.back() = 500.0 * Vec3(u(), u(), u());
      }
  dem::Walls walls = dem::make_box_walls(Vec3::Constant(-0.01 * r0), Vec3::Constant(5.97 * r0));
  for (int w = 4; w < 6; ++w) walls.control[w] = {true, 1.0e4, 0.5, 0.01};
  dem::System system(ps, walls, dem::Material{}, dem::Numerics{});
  system.run(static_cast<std::uint64_t>(steps));
  return system.state();
}

// Every field of a state as raw bytes: equal strings mean bit-equal states.
std::string state_bytes(const dem::SystemState& s) {
  std::string bytes;
  const auto put = [&](const void* data, std::size_t size) { bytes.append(static_cast<const char*>(data), size); };
  const auto put_vectors = [&](const std::vector<Vec3>& v) {
    for (const Vec3& x : v) put(x.data(), 3 * sizeof(double));
  };
  put_vectors(s.particles.position);
  put_vectors(s.particles.velocity);
  put_vectors(s.particles.angular_velocity);
  put(s.particles.radius.data(), s.particles.radius.size() * sizeof(double));
  put(s.particles.fraction.data(), s.particles.fraction.size());
  put(s.walls.position.data(), sizeof s.walls.position);
  put(s.walls.velocity.data(), sizeof s.walls.velocity);
  put(s.walls.normal_force.data(), sizeof s.walls.normal_force);
  put(s.walls.contact_stiffness.data(), sizeof s.walls.contact_stiffness);
  put(s.walls.contact_count.data(), sizeof s.walls.contact_count);
  for (const dem::WallControl& c : s.walls.control) {
    const char servo = c.servo ? 1 : 0;
    put(&servo, 1);
    for (const double d : {c.target_stress, c.gain_factor, c.max_speed}) put(&d, sizeof d);
  }
  for (const double d : {s.material.density, s.material.stiffness_per_radius, s.material.wall_stiffness,
                         s.material.friction, s.material.damping, s.numerics.timestep_safety,
                         s.numerics.density_scale, s.numerics.neighbour_skin, s.time})
    put(&d, sizeof d);
  put(&s.step, sizeof s.step);
  for (const dem::Pair& p : s.history_pairs) {
    put(&p.i, sizeof p.i);
    put(&p.j, sizeof p.j);
  }
  put_vectors(s.history_shear_force);
  return bytes;
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

void expect_identical(const Table& a, const Table& b) {
  EXPECT_EQ(a.columns, b.columns);
  EXPECT_EQ(a.units, b.units);
  ASSERT_EQ(a.rows.size(), b.rows.size());
  for (std::size_t r = 0; r < a.rows.size(); ++r) EXPECT_TRUE(same_bits(a.rows[r], b.rows[r])) << "row " << r;
}

void expect_identical(const ProtocolCheckpoint& a, const ProtocolCheckpoint& b) {
  EXPECT_EQ(a.protocol, b.protocol);
  EXPECT_TRUE(state_bytes(a.system) == state_bytes(b.system));
  ASSERT_EQ(a.scalars.size(), b.scalars.size());
  for (auto x = a.scalars.begin(), y = b.scalars.begin(); x != a.scalars.end(); ++x, ++y) {
    EXPECT_EQ(x->first, y->first);
    EXPECT_EQ(std::bit_cast<std::uint64_t>(x->second), std::bit_cast<std::uint64_t>(y->second)) << x->first;
  }
  ASSERT_EQ(a.tables.size(), b.tables.size());
  for (auto x = a.tables.begin(), y = b.tables.begin(); x != a.tables.end(); ++x, ++y) {
    EXPECT_EQ(x->first, y->first);
    expect_identical(x->second, y->second);
  }
  ASSERT_EQ(a.states.size(), b.states.size());
  for (auto x = a.states.begin(), y = b.states.begin(); x != a.states.end(); ++x, ++y) {
    EXPECT_EQ(x->first, y->first);
    EXPECT_TRUE(state_bytes(x->second) == state_bytes(y->second)) << x->first;
  }
}

ProtocolCheckpoint full_checkpoint() {
  ProtocolCheckpoint c;
  c.protocol = "consolidate";
  c.system = stepped_state(1, 60);
  // Doubles a text format would lose: signed zero, a NaN payload, the
  // smallest subnormal, 2^53 + 2 (a step counter), an inexact decimal.
  c.scalars = {{"minus_zero", -0.0},
               {"nan_payload", std::bit_cast<double>(std::uint64_t{0x7ff8000000000123})},
               {"subnormal", std::numeric_limits<double>::denorm_min()},
               {"steps", 9007199254740994.0},
               {"target_pressure", 0.1 + 0.2},
               {"infinite", -std::numeric_limits<double>::infinity()}};
  // Column order is not alphabetical and must survive.
  c.tables["consolidation"] = {{"pressure", "void_ratio", "coordination_number"},
                               {"Pa", "1", "1"},
                               {{1e4, 0.6123456789012345, 4.5}, {2e4, 1.0 / 3.0, 4.75}}};
  c.tables["empty"] = {{"time", "axial_strain"}, {"s", "1"}, {}};
  c.states["20000"] = stepped_state(2, 40);
  c.states["100000"] = stepped_state(3, 20);
  return c;
}

TEST_F(CheckpointFileTest, RoundTripIsBitExactForEveryDoubleAndName) {
  const ProtocolCheckpoint written = full_checkpoint();
  ASSERT_FALSE(written.system.history_pairs.empty()) << "no contact history to carry";
  write_checkpoint(file("c.h5"), kProvenance, written);
  const ProtocolCheckpoint back = read_checkpoint(file("c.h5"));
  expect_identical(written, back);
  EXPECT_TRUE(back.tables.at("empty").rows.empty());
}

TEST_F(CheckpointFileTest, EmptyScalarsTablesAndStatesRoundTrip) {
  ProtocolCheckpoint written;
  written.protocol = "pack";
  written.system = stepped_state(4, 5);
  write_checkpoint(file("c.h5"), kProvenance, written);
  const ProtocolCheckpoint back = read_checkpoint(file("c.h5"));
  expect_identical(written, back);
  EXPECT_TRUE(back.scalars.empty() && back.tables.empty() && back.states.empty());
}

TEST_F(CheckpointFileTest, ANewerCheckpointReplacesTheOlderOne) {
  ProtocolCheckpoint first = full_checkpoint();
  write_checkpoint(file("c.h5"), kProvenance, first);
  ProtocolCheckpoint second = first;
  second.scalars["steps"] = 1.0;
  second.tables.erase("empty");
  write_checkpoint(file("c.h5"), kProvenance, second);
  expect_identical(second, read_checkpoint(file("c.h5")));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1) << "temporary file left";
}

TEST_F(CheckpointFileTest, ProvenanceReadsBack) {
  write_checkpoint(file("c.h5"), kProvenance, full_checkpoint());
  const Provenance back = read_provenance(file("c.h5"));
  EXPECT_EQ(back.program, kProvenance.program);
  EXPECT_EQ(back.program_version, kProvenance.program_version);
  EXPECT_EQ(back.parameters_yaml, kProvenance.parameters_yaml);
  EXPECT_EQ(back.input_hashes, kProvenance.input_hashes);
  // A stage without inputs (pack) has an empty list.
  ProtocolCheckpoint c;
  c.system = stepped_state(5, 1);
  write_checkpoint(file("pack.h5"), {"triax-pack", "v0", "", {}}, c);
  EXPECT_TRUE(read_provenance(file("pack.h5")).input_hashes.empty());
  EXPECT_EQ(read_provenance(file("pack.h5")).parameters_yaml, "");
}

TEST_F(CheckpointFileTest, NamesThatWouldNestGroupsAreRefusedBeforeWriting) {
  ProtocolCheckpoint c = full_checkpoint();
  c.tables["a/b"] = {};
  EXPECT_THROW(write_checkpoint(file("c.h5"), kProvenance, c), std::invalid_argument);
  c = full_checkpoint();
  c.states[""] = c.system;
  EXPECT_THROW(write_checkpoint(file("c.h5"), kProvenance, c), std::invalid_argument);
  c = full_checkpoint();
  c.tables["rows_without_columns"] = {{}, {}, {{}, {}}};
  EXPECT_THROW(write_checkpoint(file("c.h5"), kProvenance, c), std::invalid_argument);
  EXPECT_FALSE(fs::exists(file("c.h5")));
  EXPECT_TRUE(fs::is_empty(dir_)) << "temporary file left";
}

TEST_F(CheckpointFileTest, AProtocolsRefusalOfACheckpointNamesTheFileAndSettingsErrorsPassUnchanged) {
  write_checkpoint(file("c.h5"), kProvenance, full_checkpoint());
  // The protocol refuses the checkpoint: the file's name comes first.
  EXPECT_EQ(error_of([&] {
              resume_from(file("c.h5"), [](const ProtocolCheckpoint& c) -> int {
                throw InputError(c.protocol + " checkpoint: made with another schedule");
              });
            }),
            file("c.h5") + ": " + full_checkpoint().protocol + " checkpoint: made with another schedule");
  // A settings error is the stage's to name by key: it passes as it was.
  try {
    resume_from(file("c.h5"), [](const ProtocolCheckpoint&) -> int {
      throw protocols::SettingsError("servo_gain", "must be in (0, 1]");
    });
    ADD_FAILURE() << "no SettingsError";
  } catch (const protocols::SettingsError& e) {
    EXPECT_EQ(e.field(), "servo_gain");
  }
  // An accepted checkpoint is handed over as read.
  EXPECT_EQ(resume_from(file("c.h5"), [](const ProtocolCheckpoint& c) { return c.scalars.size(); }),
            full_checkpoint().scalars.size());
}

TEST_F(CheckpointFileTest, WhatIsNotACheckpointIsNamed) {
  EXPECT_EQ(error_of([&] { read_checkpoint(file("absent.h5")); }), file("absent.h5") + ": no such file");
  std::ofstream(file("text.h5")) << "not hdf5\n";
  EXPECT_EQ(error_of([&] { read_checkpoint(file("text.h5")); }), file("text.h5") + ": not an HDF5 file");
  {  // a specimen state: an artifact, but no protocol
    ArtifactWriter writer(file("state.h5"), kProvenance);
    io::write_state(writer, "/", stepped_state(6, 1), "pack", 1e4);
    writer.commit();
  }
  EXPECT_EQ(error_of([&] { read_checkpoint(file("state.h5")); }),
            file("state.h5") + ": attribute protocol of / is missing: not a triax checkpoint");
  EXPECT_EQ(read_provenance(file("state.h5")).program, "triax-shear");
  {  // an HDF5 file from elsewhere
    const hdf5::Id f(H5Fcreate(file("other.h5").c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose);
  }
  EXPECT_EQ(error_of([&] { read_provenance(file("other.h5")); }),
            file("other.h5") + ": attribute program of / is missing: not a triax artifact");
  EXPECT_EQ(error_of([&] { read_table(file("state.h5"), "/history"); }),
            file("state.h5") + ": group /history is missing");
  EXPECT_EQ(error_of([&] { read_table(file("state.h5"), "/particles"); }),
            file("state.h5") + ": attribute columns of /particles is missing: not a table");
}

TEST_F(CheckpointFileTest, TableFromAScriptIsRead) {
  // As h5py writes by default: variable-length strings, other number types.
  const std::string path = file("script.h5");
  {
    const hdf5::Id f(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose);
    const hdf5::Id g(H5Gcreate2(f.get(), "history", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
    const hdf5::Id type(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(type.get(), H5T_VARIABLE);
    const hsize_t two = 2;
    const hdf5::Id space(H5Screate_simple(1, &two, nullptr), H5Sclose);
    const hdf5::Id columns(H5Acreate2(g.get(), "columns", type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT),
                           H5Aclose);
    const char* names[] = {"step", "q"};
    hdf5::check(H5Awrite(columns.get(), type.get(), names), "write columns");
    const hsize_t three = 3;
    const hdf5::Id rows(H5Screate_simple(1, &three, nullptr), H5Sclose);
    const std::int32_t steps[] = {0, 10, 20};
    const float q[] = {0.5f, 1.25f, 2.0f};
    const hdf5::Id d1(H5Dcreate2(g.get(), "step", H5T_STD_I32LE, rows.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                      H5Dclose);
    hdf5::check(H5Dwrite(d1.get(), H5T_NATIVE_INT32, H5S_ALL, H5S_ALL, H5P_DEFAULT, steps), "write step");
    const hdf5::Id d2(H5Dcreate2(g.get(), "q", H5T_IEEE_F32LE, rows.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                      H5Dclose);
    hdf5::check(H5Dwrite(d2.get(), H5T_NATIVE_FLOAT, H5S_ALL, H5S_ALL, H5P_DEFAULT, q), "write q");
  }
  const Table table = read_table(path, "/history");
  EXPECT_EQ(table.columns, (std::vector<std::string>{"step", "q"}));
  EXPECT_EQ(table.units, (std::vector<std::string>{"", ""}));
  EXPECT_EQ(table.rows, (std::vector<std::vector<double>>{{0, 0.5}, {10, 1.25}, {20, 2.0}}));
}

TEST_F(CheckpointFileTest, RaggedTableIsNamed) {
  {
    ArtifactWriter writer(file("t.h5"), kProvenance);
    writer.write_table("/history", {"a", "b"}, {{1, 2}, {3, 4}}, {"1", "1"});
    writer.commit();
  }
  {
    const hdf5::Id f(H5Fopen(file("t.h5").c_str(), H5F_ACC_RDWR, H5P_DEFAULT), H5Fclose);
    hdf5::check(H5Ldelete(f.get(), "/history/b", H5P_DEFAULT), "delete");
    const hdf5::Id g(H5Gopen2(f.get(), "/history", H5P_DEFAULT), H5Gclose);
    const double three[] = {1, 2, 3};
    hdf5::write_doubles(g.get(), "b", {3}, three, "1");
  }
  EXPECT_EQ(error_of([&] { read_table(file("t.h5"), "/history"); }),
            file("t.h5") + ": /history/b has 3 rows, /history/a has 2");
}

}  // namespace
}  // namespace triax::stage
