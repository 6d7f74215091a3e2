#include "io/config.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "core/input_error.hpp"
#include "dem/material.hpp"
#include "io/engine_config.hpp"
#include "test_support.hpp"

namespace triax::io {
namespace {

using testing::error_of;

namespace fs = std::filesystem;

constexpr double inf = std::numeric_limits<double>::infinity();
const Range any{-inf, inf, false, false};
const Range unit{0, 1, true, false};

class ConfigTest : public testing::FreshDirTest {
 protected:
  std::string write(const std::string& name, const std::string& text) {
    const fs::path path = dir_ / name;
    std::ofstream(path) << text;
    return path.string();
  }
};


TEST_F(ConfigTest, DefaultsApplyWithoutAFile) {
  Config config;
  EXPECT_EQ(config.source(), "(defaults)");
  EXPECT_EQ(config.get_double("material.friction", 0.5, Range{0, inf, true, false}), 0.5);
  EXPECT_EQ(config.get_int("specimen.seed", 7, Range{0, inf}), 7);
  EXPECT_FALSE(config.has("material.friction"));
  EXPECT_NO_THROW(config.require_all_used());
}

TEST_F(ConfigTest, SetOverridesTheFileAndCreatesPaths) {
  const std::string path = write("run.yaml", "material:\n  friction: 0.3\n  damping: 0.6\n");
  Config config = Config::from_file(path);
  config.set("material.friction=0.4");
  config.set("shear.strain_rate_per_s=2");  // absent from the file
  EXPECT_EQ(config.source(), path);
  EXPECT_EQ(config.get_double("material.friction", 0.5, any), 0.4);
  EXPECT_EQ(config.get_double("material.damping", 0.7, unit), 0.6);
  EXPECT_EQ(config.get_double("shear.strain_rate_per_s", 1.0, any), 2.0);
  EXPECT_TRUE(config.has("material"));
  EXPECT_NO_THROW(config.require_all_used());
}

TEST_F(ConfigTest, SetValueIsYamlSoAListParses) {
  Config config;
  config.set("consolidate.pressures_kpa=[10,20,50]");
  EXPECT_EQ(config.get_double_list("consolidate.pressures_kpa", {}, Range{0, inf, false, false}, true),
            (std::vector<double>{10, 20, 50}));
}

TEST_F(ConfigTest, SetReplacesAWholeSection) {
  const std::string path = write("run.yaml", "consolidate:\n  pressures_kpa: [1, 2]\n");
  Config config = Config::from_file(path);
  config.set("consolidate=5");
  EXPECT_EQ(config.get_double("consolidate", 0, any), 5);
  EXPECT_NO_THROW(config.require_all_used());
}

TEST_F(ConfigTest, SetTurnsAValueIntoASection) {
  Config config = Config::from_file(write("run.yaml", "shear: 3\n"));
  config.set("shear.final_axial_strain=0.25");
  EXPECT_EQ(config.get_double("shear.final_axial_strain", 0.2, any), 0.25);
  EXPECT_NO_THROW(config.require_all_used());
}

TEST_F(ConfigTest, NullSectionMeansAllDefaults) {
  // `material:` with every child commented out.
  Config config = Config::from_file(write("run.yaml", "material:\n  # friction: 0.3\n"));
  EXPECT_FALSE(config.has("material"));
  EXPECT_EQ(config.get_double("material.friction", 0.5, any), 0.5);
  EXPECT_NO_THROW(config.require_all_used());
}

TEST_F(ConfigTest, OutOfRangeNamesFileKeyValueAndRange) {
  const std::string path = write("run.yaml", "material:\n  damping: 1.2\n");
  Config config = Config::from_file(path);
  EXPECT_EQ(error_of([&] { config.get_double("material.damping", 0.7, unit); }),
            path + ": material.damping = 1.2 is outside the allowed range [0, 1)");
}

TEST_F(ConfigTest, SetErrorsNameSet) {
  Config config;
  config.set("material.friction=abc");
  EXPECT_EQ(error_of([&] { config.get_double("material.friction", 0.5, any); }),
            "--set: material.friction = abc is not a number");
  EXPECT_NE(error_of([] { Config().set("material.friction"); }).find("KEY=VALUE"), std::string::npos);
  EXPECT_NE(error_of([] { Config().set("=1"); }).find("empty key"), std::string::npos);
  EXPECT_NE(error_of([] { Config().set("a..b=1"); }).find("empty key"), std::string::npos);
}

TEST_F(ConfigTest, TypeErrorsNameTheKey) {
  const std::string path = write("run.yaml", "material:\n  friction: {a: 1}\n  damping: [1]\nshear: 3\n");
  Config config = Config::from_file(path);
  EXPECT_NE(error_of([&] { config.get_double("material.friction", 0.5, any); }).find(path + ": material.friction"),
            std::string::npos);
  EXPECT_EQ(error_of([&] { config.get_double("material.damping", 0.7, unit); }),
            path + ": material.damping = [1] is not a number");
  EXPECT_NE(error_of([&] { config.get_double("shear.strain_rate_per_s", 1, any); }).find("shear = 3 is not a section"),
            std::string::npos);
  EXPECT_NE(error_of([&] { config.get_bool("material.damping", false); }).find("is not true or false"),
            std::string::npos);
}

TEST_F(ConfigTest, NonFiniteRefusedUnlessTheRangeAdmitsInfinity) {
  Config config;
  config.set("a=.inf");
  config.set("b=.nan");
  config.set("c=-.inf");
  EXPECT_EQ(error_of([&] { config.get_double("a", 0, Range{0, inf, true, false}); }),
            "--set: a = .inf is outside the allowed range [0, inf)");
  EXPECT_NE(error_of([&] { config.get_double("b", 0, Range{-inf, inf}); }), "");
  EXPECT_EQ(config.get_double("c", 0, Range{-inf, 0}), -inf);
}

TEST_F(ConfigTest, UnknownKeyGetsTheClosestReadKey) {
  const std::string path = write("config.yaml", "materail:\n  friction: 0.3\nzzz: 1\n");
  Config config = Config::from_file(path);
  config.get_double("material.friction", 0.5, any);
  const std::string message = error_of([&] { config.require_all_used(); });
  EXPECT_NE(message.find(path + ": unknown key 'materail.friction' (did you mean 'material.friction'?)"),
            std::string::npos);
  // Nothing read is close to "zzz": no suggestion rather than a silly one.
  EXPECT_NE(message.find(path + ": unknown key 'zzz'"), std::string::npos);
  EXPECT_EQ(message.find("'zzz' (did you mean"), std::string::npos);
}

TEST_F(ConfigTest, YamlSyntaxErrorNamesFileAndLine) {
  // Line 3 has a second ": " in a plain value.
  const std::string path = write("bad.yaml", "material:\n  friction: 0.3\n  damping: 0.7: 1\n");
  const std::string message = error_of([&] { Config::from_file(path); });
  EXPECT_EQ(message.rfind(path + ":3:15: YAML syntax error", 0), 0u) << message;
}

TEST_F(ConfigTest, MissingFileAndDuplicateKeysAreRefused) {
  EXPECT_NE(error_of([&] { Config::from_file((dir_ / "absent.yaml").string()); }).find("absent.yaml"),
            std::string::npos);
  EXPECT_NE(error_of([&] { Config::from_file(dir_.string()); }).find("cannot open"), std::string::npos);
  const std::string path = write("dup.yaml", "material:\n  friction: 0.3\nmaterial.friction: 0.4\n");
  EXPECT_NE(error_of([&] { Config::from_file(path); }).find("duplicate key 'material.friction' (line 3)"),
            std::string::npos);
}

TEST_F(ConfigTest, IntegersRefuseFractions) {
  Config config;
  config.set("specimen.seed=1.5");
  config.set("specimen.coarse_count=+3775");
  EXPECT_EQ(error_of([&] { config.get_int("specimen.seed", 1, Range{0, inf}); }),
            "--set: specimen.seed = 1.5 is not an integer");
  EXPECT_EQ(config.get_int("specimen.coarse_count", 1, Range{1, inf}), 3775);
}

TEST_F(ConfigTest, ListsMustIncreaseStrictlyAndStayInRange) {
  Config config;
  config.set("a=[10, 50, 50]");
  config.set("b=[10, -1]");
  config.set("c=10");
  EXPECT_EQ(error_of([&] { config.get_double_list("a", {}, any, true); }),
            "--set: a = [10, 50, 50] is not strictly increasing (element 2)");
  EXPECT_EQ(config.get_double_list("a", {}, any, false), (std::vector<double>{10, 50, 50}));
  EXPECT_EQ(error_of([&] { config.get_double_list("b", {}, Range{0, inf}, false); }),
            "--set: b[1] = -1 is outside the allowed range [0, inf]");
  EXPECT_NE(error_of([&] { config.get_double_list("c", {}, any, false); }).find("is not a list"), std::string::npos);
}

TEST_F(ConfigTest, ANullValueIsTheDefaultAndCountsAsRead) {
  Config config;
  config.set("pack.friction=0.3");
  config.set("pack.friction=");  // a later set clears it, as a pipeline's `set: {pack.friction: null}`
  config.set("pack.steps=~");
  EXPECT_FALSE(config.has("pack.friction"));
  EXPECT_EQ(config.get_double("pack.friction", 0.25, Range{0, 1}), 0.25);
  EXPECT_EQ(config.get_int("pack.steps", 7, Range{0, 10}), 7);
  EXPECT_NO_THROW(config.require_all_used());
}

TEST_F(ConfigTest, StringsBoolsAndOptionals) {
  Config config;
  config.set("specimen.import_csv=data/spheres.csv");
  config.set("run.quiet=true");
  config.set("run.cleared=");
  EXPECT_EQ(config.get_optional_string("specimen.import_csv"), "data/spheres.csv");
  EXPECT_EQ(config.get_optional_string("run.cleared"), std::nullopt);
  EXPECT_EQ(config.get_optional_string("run.absent"), std::nullopt);
  EXPECT_TRUE(config.get_bool("run.quiet", false));
  EXPECT_EQ(config.get_string("run.name", "study"), "study");
}

// Reads the same keys from any config; the round-trip test compares them.
struct Values {
  double friction;
  std::int64_t seed;
  bool quiet;
  std::string name;
  std::optional<std::string> csv;
  std::vector<double> pressures;
  bool operator==(const Values&) const = default;
};

Values read_values(Config& config) {
  Values v;
  v.friction = config.get_double("material.friction", 0.5, any);
  v.seed = config.get_int("specimen.seed", 1, Range{0, inf});
  v.quiet = config.get_bool("run.quiet", false);
  v.name = config.get_string("run.name", "study");
  v.csv = config.get_optional_string("specimen.import_csv");
  v.pressures = config.get_double_list("consolidate.pressures_kpa", {10, 20}, any, true);
  return v;
}

TEST_F(ConfigTest, ResolvedYamlIsDeterministicAndRoundTrips) {
  Config first;
  first.set("material.friction=0.1");  // 0.1 is not exact in binary: %.17g must round-trip it
  first.set("run.name=\"a \\\"quoted\\\" name: with\\ttab\"");  // quoted, else YAML reads a map
  first.set("consolidate.pressures_kpa=[1e-7, 12.5, 1e3]");
  const Values values = read_values(first);
  const std::string text = first.resolved_yaml();

  // Same effective values, reached differently and read in another order.
  Config second = Config::from_file(write("other.yaml", "run: {name: \"a \\\"quoted\\\" name: with\\ttab\"}\n"));
  second.set("consolidate.pressures_kpa=[0.0000001, 12.5, 1000]");
  second.get_double_list("consolidate.pressures_kpa", {10, 20}, any, true);
  second.set("material.friction=0.10000000000000000555");
  EXPECT_EQ(read_values(second), values);
  EXPECT_EQ(second.resolved_yaml(), text);

  EXPECT_EQ(text,
            "consolidate:\n  pressures_kpa: [9.9999999999999995e-08, 12.5, 1000]\n"
            "material:\n  friction: 0.10000000000000001\n"
            "run:\n  name: \"a \\\"quoted\\\" name: with\\ttab\"\n  quiet: false\n"
            "specimen:\n  import_csv: null\n  seed: 1\n");

  Config reread = Config::from_file(write("resolved.yaml", text));
  EXPECT_EQ(read_values(reread), values);
  EXPECT_EQ(reread.resolved_yaml(), text);
  EXPECT_NO_THROW(reread.require_all_used());
}

TEST_F(ConfigTest, EmptyFileAndEmptyReadGiveDefaults) {
  Config config = Config::from_file(write("empty.yaml", ""));
  EXPECT_EQ(config.resolved_yaml(), "{}\n");
  EXPECT_EQ(config.get_double("x", 3, any), 3);
  EXPECT_NE(error_of([&] { Config::from_file(write("scalar.yaml", "3\n")); }).find("mapping"), std::string::npos);
}

TEST_F(ConfigTest, ChoicesRefuseOthersAndMayLeaveTheirDefaultUnrecorded) {
  Config config;
  EXPECT_EQ(config.get_choice("a.kept", {"x", "y"}), "x");
  EXPECT_EQ(config.get_choice("a.omitted", {"x", "y"}, /*omit_default=*/true), "x");
  config.set("a.given=y");
  EXPECT_EQ(config.get_choice("a.given", {"x", "y"}, true), "y");
  EXPECT_EQ(config.resolved_yaml(), "a:\n  given: \"y\"\n  kept: \"x\"\n");

  Config bad;
  bad.set("a.b=z");
  const std::string message = error_of([&] { bad.get_choice("a.b", {"x", "y"}); });
  EXPECT_EQ(message, "--set: a.b = z is not one of x, y");
  Config explicit_default;  // given at its default: the same run as not given
  explicit_default.set("a.b=x");
  EXPECT_EQ(explicit_default.get_choice("a.b", {"x", "y"}, true), "x");
  EXPECT_NO_THROW(explicit_default.require_all_used());
  EXPECT_EQ(explicit_default.resolved_yaml(), Config().resolved_yaml());
}

TEST(RangeTest, Describe) {
  EXPECT_EQ((Range{0, 1, true, false}).describe(), "[0, 1)");
  EXPECT_EQ((Range{0, inf, false, false}).describe(), "(0, inf)");
  EXPECT_EQ((Range{-inf, 0.25}).describe(), "[-inf, 0.25]");
}

TEST(EngineConfigTest, DefaultsAreTheStudyValuesInSi) {
  Config config;
  const dem::Material material = read_material(config);
  const dem::Numerics numerics = read_numerics(config);
  // Expected values: INTERFACES.md defaults, stiffness 400 MPa -> 4e8 Pa.
  EXPECT_EQ(material.density, 2530.0);
  EXPECT_EQ(material.stiffness_per_radius, 4.0e8);
  EXPECT_EQ(material.wall_stiffness, 1.0e7);
  EXPECT_EQ(material.friction, 0.5);
  EXPECT_EQ(material.damping, 0.7);
  EXPECT_EQ(numerics.timestep_safety, 0.2);
  EXPECT_EQ(numerics.density_scale, 1.0);
  EXPECT_EQ(numerics.neighbour_skin, 0.2);
  EXPECT_NE(config.resolved_yaml().find("stiffness_mpa: 400\n"), std::string::npos);
  EXPECT_EQ(material.stiffness_reading, dem::StiffnessReading::ball_property);
  EXPECT_EQ(config.resolved_yaml().find("stiffness_reading"), std::string::npos);  // added later: unrecorded
}

TEST(EngineConfigTest, StiffnessReadingIsAChoiceRecordedWhenNotTheDefault) {
  Config config;
  config.set("material.stiffness_reading=contact_property");
  EXPECT_EQ(read_material(config).stiffness_reading, dem::StiffnessReading::contact_property);
  EXPECT_NE(config.resolved_yaml().find("stiffness_reading: \"contact_property\"\n"), std::string::npos);
  Config bad;
  bad.set("material.stiffness_reading=contact");
  EXPECT_EQ(error_of([&] { read_material(bad); }),
            "--set: material.stiffness_reading = contact is not one of ball_property, contact_property");
}

TEST(EngineConfigTest, ParticleOrderIsAChoiceRecordedWhenNotTheDefault) {
  Config plain;
  EXPECT_EQ(read_numerics(plain).particle_order, dem::ParticleOrder::z_curve);
  EXPECT_EQ(plain.resolved_yaml().find("particle_order"), std::string::npos);  // added later: unrecorded
  Config config;
  config.set("numerics.particle_order=slabs");
  EXPECT_EQ(read_numerics(config).particle_order, dem::ParticleOrder::slabs);
  EXPECT_NE(config.resolved_yaml().find("particle_order: \"slabs\"\n"), std::string::npos);
  Config bad;
  bad.set("numerics.particle_order=hilbert");
  EXPECT_EQ(error_of([&] { read_numerics(bad); }),
            "--set: numerics.particle_order = hilbert is not one of z_curve, slabs");
}

TEST(EngineConfigTest, RangesMatchTheEngineValidation) {
  // Each value is just outside the range dem::validate() enforces.
  const std::vector<std::pair<std::string, std::string>> refused = {
      {"material.density_kg_m3=0", "(0, inf)"},  {"material.stiffness_mpa=-1", "(0, inf)"},
      {"material.wall_stiffness_n_m=0", "(0, inf)"}, {"material.friction=-0.1", "[0, inf)"},
      {"material.friction=.inf", "[0, inf)"},     {"material.damping=1", "[0, 1)"},
      {"numerics.timestep_safety=0", "(0, 1]"},   {"numerics.timestep_safety=1.01", "(0, 1]"},
      {"numerics.density_scale=0.5", "[1, inf)"}, {"numerics.neighbour_skin=2.5", "(0, 2]"},
  };
  for (const auto& [setting, range] : refused) {
    Config config;
    config.set(setting);
    const std::string message = error_of([&] {
      read_material(config);
      read_numerics(config);
    });
    EXPECT_EQ(message.rfind("--set: ", 0), 0u) << setting << ": " << message;
    EXPECT_NE(message.find(range), std::string::npos) << setting << ": " << message;
  }
  Config edges;
  edges.set("material.damping=0");
  edges.set("numerics.timestep_safety=1");
  edges.set("numerics.neighbour_skin=2");
  EXPECT_NO_THROW(read_numerics(edges));
  EXPECT_EQ(read_material(edges).damping, 0.0);
}

}  // namespace
}  // namespace triax::io
