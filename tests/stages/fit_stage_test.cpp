// triax-fit end to end: a CSV of the study's grid and hand-made shear
// artifacts in, fit.h5 and fit.yaml out (the documented shape), the same
// bytes twice, and the keys and inputs it refuses.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "../fit/synthetic_peaks.hpp"
#include "../io/test_support.hpp"
#include "core/input_error.hpp"
#include "core/run_program.hpp"
#include "io/artifact_file.hpp"
#include "stage/checkpoint_file.hpp"
#include "stage/fit_stage.hpp"
#include "stage/program.hpp"

namespace triax {
namespace {

using io::testing::error_of;

std::string bytes_of(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

class FitStage : public io::testing::FreshDirTest {
 protected:
  std::string study_csv(double noise = 0.0) {
    const std::string path = file("peaks.csv");
    fit::testing::write_peaks_csv(path, fit::testing::study_peaks(fit::testing::kPublishedEq10, noise, 3));
    return path;
  }
  stage::StageOptions options(const std::vector<std::string>& inputs, const std::string& out) {
    stage::StageOptions o;
    o.inputs = inputs;
    o.out = file(out);
    o.quiet = true;
    return o;
  }
  std::string shear_artifact(const std::string& name, double fines, double pressure_kpa, double peak,
                             const std::string& stage = "shear") {
    return fit::testing::write_shear_artifact(file(name), fines, pressure_kpa, peak, stage);
  }
};

void expect_estimate(const YAML::Node& node, const char* name) {
  ASSERT_TRUE(node[name].IsMap()) << name;
  EXPECT_TRUE(std::isfinite(node[name]["value"].as<double>())) << name;
  EXPECT_GE(node[name]["stderr"].as<double>(), 0.0) << name;
}

TEST_F(FitStage, CsvGivesFitH5AndFitYamlInTheDocumentedShape) {
  const stage::StageOptions o = options({study_csv(0.01)}, "fit.h5");
  ASSERT_EQ(stage::run_fit_stage(o), 0);
  ASSERT_TRUE(std::filesystem::exists(o.out));
  ASSERT_EQ(stage::fit_yaml_path_for(o.out), file("fit.yaml"));
  const YAML::Node yaml = YAML::LoadFile(file("fit.yaml"));

  const YAML::Node eq10 = yaml["eq10"];
  ASSERT_TRUE(eq10.IsMap());
  for (const char* name : {"A", "a_f_kpa", "b_f_kpa", "c_f", "eta_f"}) expect_estimate(eq10, name);
  EXPECT_NEAR(eq10["A"]["value"].as<double>(), -0.274, 0.05);
  EXPECT_NEAR(eq10["b_f_kpa"]["value"].as<double>(), 247, 50);
  EXPECT_GT(eq10["r2"].as<double>(), 0.95);
  EXPECT_EQ(eq10["points"].as<int>(), 70);
  EXPECT_EQ(eq10["residuals"].size(), 70u);

  const YAML::Node eq9 = yaml["eq9"];
  ASSERT_TRUE(eq9.IsSequence());
  ASSERT_EQ(eq9.size(), 7u);
  for (std::size_t k = 0; k < eq9.size(); ++k) {
    EXPECT_NEAR(eq9[k]["fines_content"].as<double>(), fit::testing::kStudyFines[k], 1e-12);
    for (const char* name : {"A1", "p1_kpa", "eta0"}) expect_estimate(eq9[k], name);
    EXPECT_LE(eq9[k]["r2"].as<double>(), 1.0);
    EXPECT_EQ(eq9[k]["points"].as<int>(), 10);
  }
  ASSERT_TRUE(yaml["eq9_undetermined"].IsSequence());  // fit.undetermined = error: always []
  EXPECT_EQ(yaml["eq9_undetermined"].size(), 0u);
  EXPECT_TRUE(yaml["trends"]["p1_decreasing"].IsScalar());
  EXPECT_LT(yaml["trends"]["p1_slope_kpa"].as<double>(), 0.0);  // a_f = -591
  EXPECT_GT(yaml["trends"]["eta0_slope"].as<double>(), 0.0);    // c_f = 1.04

  // fit.h5 holds the same numbers (full precision; YAML has 10 digits).
  EXPECT_EQ(io::read_string_attribute(o.out, "/", "stage"), "fit");
  EXPECT_EQ(io::read_string_attribute(o.out, "/", "program"), "triax-fit");
  EXPECT_NEAR(io::read_double_attribute(o.out, "/eq10", "A"), eq10["A"]["value"].as<double>(), 1e-9);
  EXPECT_NEAR(io::read_double_attribute(o.out, "/eq10", "A_stderr"), eq10["A"]["stderr"].as<double>(), 1e-12);
  EXPECT_NEAR(io::read_double_attribute(o.out, "/eq9/6", "p1_kpa"), eq9[6]["p1_kpa"]["value"].as<double>(), 1e-6);
  EXPECT_EQ(io::list_groups(o.out, "/eq9").size(), 7u);
  EXPECT_EQ(io::read_double_attribute(o.out, "/eq9", "undetermined_groups"), 0.0);
  EXPECT_TRUE(io::list_groups(o.out, "/eq9_undetermined").empty());
}

TEST_F(FitStage, TwoRunsGiveTheSameBytes) {
  const std::string csv = study_csv(0.01);
  std::filesystem::create_directories(dir_ / "a");
  std::filesystem::create_directories(dir_ / "b");
  ASSERT_EQ(stage::run_fit_stage(options({csv}, "a/fit.h5")), 0);
  ASSERT_EQ(stage::run_fit_stage(options({csv}, "b/fit.h5")), 0);
  EXPECT_EQ(bytes_of(file("a/fit.h5")), bytes_of(file("b/fit.h5")));
  EXPECT_EQ(bytes_of(file("a/fit.yaml")), bytes_of(file("b/fit.yaml")));
  EXPECT_FALSE(bytes_of(file("a/fit.yaml")).empty());
}

TEST_F(FitStage, ShearArtifactsGroupByMeasuredFinesContent) {
  // Two nominal fines contents, measured slightly off (whole particles), at
  // four pressures each; peaks from the published Eq. 10.
  std::vector<std::string> inputs;
  int k = 0;
  for (const double nominal : {0.0, 0.2})
    for (const double p : {20.0, 100.0, 300.0, 1000.0}) {
      const double f = nominal == 0.0 ? 0.0 : nominal + (k % 2 ? 0.0013 : -0.0013);
      const double eta = fit::Eq10::stress_ratio(fit::testing::kPublishedEq10.data(), f, p);
      inputs.push_back(shear_artifact("shear_" + std::to_string(k++) + ".h5", f, p, eta));
    }
  const stage::StageOptions o = options(inputs, "fit.out");  // no .h5: fit.out.yaml beside it
  ASSERT_EQ(stage::run_fit_stage(o), 0);
  const YAML::Node yaml = YAML::LoadFile(file("fit.out.yaml"));
  ASSERT_EQ(yaml["eq9"].size(), 2u);
  EXPECT_NEAR(yaml["eq9"][1]["fines_content"].as<double>(), 0.2, 1e-12);
  EXPECT_EQ(yaml["eq9"][1]["points"].as<int>(), 4);
  EXPECT_NEAR(yaml["eq10"]["A"]["value"].as<double>(), -0.274, 1e-6);
  EXPECT_NEAR(io::read_double_attribute(o.out, "/eq9/1", "fines_content"), 0.2, 1e-12);
}

TEST_F(FitStage, OneFinesContentFitsEq9AndSkipsEq10UnlessRequired) {
  const std::string path = file("one.csv");
  fit::testing::write_peaks_csv(path, fit::testing::synthetic_peaks<fit::Eq10>(
                                          fit::testing::kPublishedEq10, {0.1}, fit::testing::kStudyPressuresKpa));
  stage::StageOptions o = options({path}, "fit.h5");
  ASSERT_EQ(stage::run_fit_stage(o), 0);
  const YAML::Node yaml = YAML::LoadFile(file("fit.yaml"));
  EXPECT_TRUE(yaml["eq10"].IsNull());
  EXPECT_NE(yaml["eq10_skipped"].as<std::string>().find("2 or more fines contents"), std::string::npos);
  EXPECT_EQ(yaml["eq9"].size(), 1u);
  EXPECT_EQ(io::read_double_attribute(o.out, "/", "eq10_fitted"), 0.0);

  o.sets = {"fit.require_eq10=true"};
  o.out = file("required.h5");
  EXPECT_NE(error_of([&] { stage::run_fit_stage(o); }).find("fit.require_eq10 is true"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(o.out));
}

TEST_F(FitStage, RefusesUnknownKeysBadValuesAndOtherArtifacts) {
  const std::string csv = study_csv();
  stage::StageOptions o = options({csv}, "fit.h5");
  o.sets = {"fit.fines_tolerance=0.02"};
  EXPECT_NE(error_of([&] { stage::run_fit_stage(o); }).find("fit.fines_tolerance"), std::string::npos);
  o.sets = {"fit.fines_content_tolerance=0.5"};
  EXPECT_NE(error_of([&] { stage::run_fit_stage(o); }).find("[0, 0.5)"), std::string::npos);
  // A preset's simulation sections are left to the simulation stages.
  o.sets = {"material.friction=0.3", "shear.strain_rate_per_s=1"};
  EXPECT_EQ(stage::run_fit_stage(o), 0);

  const std::string pack = shear_artifact("pack.h5", 0.05, 10, 1.0, "pack");
  o = options({csv, pack}, "fit2.h5");
  EXPECT_NE(error_of([&] { stage::run_fit_stage(o); }).find(pack + ": a \"pack\" artifact"), std::string::npos);
  // Bad input is exit status 2 through the program wrapper.
  EXPECT_EQ(core::run_program("triax-fit", [&] { return stage::run_fit_stage(o); }), 2);
  EXPECT_FALSE(std::filesystem::exists(o.out));
  o = options({csv}, "no_such_dir/fit.h5");
  EXPECT_NE(error_of([&] { stage::run_fit_stage(o); }).find("does not exist"), std::string::npos);
}

TEST_F(FitStage, SkipModeListsUndeterminedGroupsInFitYamlAndFitH5) {
  // The study's grid with flat peaks at f_c = 0.1: refused by default, listed with fit.undetermined = skip.
  std::vector<fit::Peak> peaks = fit::testing::study_peaks(fit::testing::kPublishedEq10, 0.01, 3);
  for (fit::Peak& p : peaks)
    if (p.fines_content == 0.1) p.peak_stress_ratio = 1.3;
  const std::string csv = file("peaks.csv");
  fit::testing::write_peaks_csv(csv, peaks);
  stage::StageOptions o = options({csv}, "fit.h5");
  const std::string message = error_of([&] { stage::run_fit_stage(o); });
  ASSERT_NE(message.find("the peak stress ratio is 1.3 at every pressure"), std::string::npos) << message;
  // The refusal ends with the inputs' paths; the reason kept in skip mode
  // names inputs by place only, so the artifact does not depend on paths.
  EXPECT_NE(message.find("\n  --in[0] = " + csv), std::string::npos) << message;
  const std::string refused = message.substr(0, message.find('\n'));
  EXPECT_EQ(refused.find(csv), std::string::npos) << refused;
  EXPECT_FALSE(std::filesystem::exists(o.out));

  std::filesystem::create_directories(dir_ / "b");
  o.sets = {"fit.undetermined=skip"};
  ASSERT_EQ(stage::run_fit_stage(o), 0);
  const YAML::Node yaml = YAML::LoadFile(file("fit.yaml"));
  EXPECT_EQ(yaml["eq9"].size(), 6u);
  EXPECT_TRUE(yaml["eq10"].IsMap());
  EXPECT_EQ(yaml["eq10"]["points"].as<int>(), 70);
  EXPECT_TRUE(yaml["trends"].IsMap());
  const YAML::Node undetermined = yaml["eq9_undetermined"];
  ASSERT_TRUE(undetermined.IsSequence());
  ASSERT_EQ(undetermined.size(), 1u);
  ASSERT_TRUE(undetermined[0].IsMap());
  EXPECT_EQ(undetermined[0].size(), 3u);
  EXPECT_NEAR(undetermined[0]["fines_content"].as<double>(), 0.1, 1e-12);
  EXPECT_EQ(undetermined[0]["points"].as<int>(), 10);
  EXPECT_EQ(undetermined[0]["reason"].as<std::string>(), refused);

  EXPECT_EQ(io::read_double_attribute(o.out, "/eq9", "groups"), 6.0);
  EXPECT_EQ(io::read_double_attribute(o.out, "/eq9", "undetermined_groups"), 1.0);
  EXPECT_EQ(io::list_groups(o.out, "/eq9").size(), 6u);
  EXPECT_NEAR(io::read_double_attribute(o.out, "/eq9_undetermined/0", "fines_content"), 0.1, 1e-12);
  EXPECT_EQ(io::read_double_attribute(o.out, "/eq9_undetermined/0", "points"), 10.0);
  EXPECT_EQ(io::read_string_attribute(o.out, "/eq9_undetermined/0", "reason"), refused);
  EXPECT_NEAR(io::read_double_attribute(o.out, "/eq9/2", "fines_content"), 0.15, 1e-12);  // k over the determined
  const core::Table table = io::read_table(o.out, "/peaks");
  ASSERT_EQ(table.rows.size(), 70u);
  for (const std::vector<double>& row : table.rows) {
    const bool bad = row[0] == 0.1;
    if (bad)
      EXPECT_EQ(row[3], -1.0);  // group
    else
      EXPECT_GE(row[3], 0.0);
    EXPECT_EQ(std::isnan(row[5]), bad) << row[0];  // eq9_residual
  }

  // The same bytes again.
  o.out = file("b/fit.h5");
  ASSERT_EQ(stage::run_fit_stage(o), 0);
  EXPECT_EQ(bytes_of(file("fit.h5")), bytes_of(file("b/fit.h5")));
  EXPECT_EQ(bytes_of(file("fit.yaml")), bytes_of(file("b/fit.yaml")));
}

TEST_F(FitStage, SkipModeSucceedsWhenNothingIsDetermined) {
  const std::string csv = file("flat.csv");
  fit::testing::write_peaks_csv(csv, fit::testing::synthetic_peaks<fit::Eq9>({0.0, 100, 1.3}, {0.1, 0.2},
                                                                             fit::testing::kStudyPressuresKpa));
  stage::StageOptions o = options({csv}, "fit.h5");
  o.sets = {"fit.undetermined=skip"};
  EXPECT_EQ(core::run_program("triax-fit", [&] { return stage::run_fit_stage(o); }), 0);
  const YAML::Node yaml = YAML::LoadFile(file("fit.yaml"));
  EXPECT_TRUE(yaml["eq10"].IsNull());
  EXPECT_NE(yaml["eq10_skipped"].as<std::string>().find("Eq. 10 (20 peaks)"), std::string::npos);
  ASSERT_TRUE(yaml["eq9"].IsSequence());
  EXPECT_EQ(yaml["eq9"].size(), 0u);
  EXPECT_TRUE(yaml["trends"].IsNull());
  ASSERT_EQ(yaml["eq9_undetermined"].size(), 2u);
  EXPECT_NEAR(yaml["eq9_undetermined"][1]["fines_content"].as<double>(), 0.2, 1e-12);
  EXPECT_EQ(io::read_double_attribute(o.out, "/", "fines_contents"), 0.0);
  EXPECT_EQ(io::read_double_attribute(o.out, "/eq9", "undetermined_groups"), 2.0);
  EXPECT_EQ(io::list_groups(o.out, "/eq9_undetermined").size(), 2u);
}

TEST_F(FitStage, RefusesABadValueOfFitUndetermined) {
  stage::StageOptions o = options({study_csv()}, "fit.h5");
  o.sets = {"fit.undetermined=ignore"};
  const std::string message = error_of([&] { stage::run_fit_stage(o); });
  EXPECT_NE(message.find("fit.undetermined"), std::string::npos) << message;
  EXPECT_NE(message.find("\"error\" or \"skip\""), std::string::npos) << message;
  EXPECT_FALSE(std::filesystem::exists(o.out));
  o.sets = {"fit.undetermined=error"};
  EXPECT_EQ(stage::run_fit_stage(o), 0);
}

}  // namespace
}  // namespace triax
