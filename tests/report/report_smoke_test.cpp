// triax-report on the smoke pipeline's artifacts (the CTest fixture
// SmokePipeline.Run fills the store): every figure drawn, non-empty, with
// the series the inputs call for; the page, report.h5 and every XDMF file
// of the store checked; reruns byte-identical; bad input refused without
// touching an existing report.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "io/artifact_file.hpp"
#include "io/artifact_values.hpp"
#include "io/data_hash.hpp"
#include "io/xdmf_check.hpp"
#include "report/gnuplot.hpp"
#include "report/published.hpp"
#include "stage/checkpoint_file.hpp"

namespace triax::report {
namespace {

namespace fs = std::filesystem;
const fs::path kStore = TRIAX_SMOKE_STORE;
const fs::path kRuns = kStore / "by-name" / "smoke";

std::string text_of(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The smoke pipeline's outputs but the report's, by run id.
std::vector<std::string> smoke_artifacts() {
  std::vector<std::string> paths;
  for (const auto& entry : fs::directory_iterator(kRuns))
    if (entry.path().filename() != "report") paths.push_back((entry.path() / "out.h5").string());
  std::sort(paths.begin(), paths.end());
  return paths;
}

int run_report(const std::vector<std::string>& inputs, const fs::path& out, const std::string& extra = "") {
  std::string command = std::string(TRIAX_REPORT_PROGRAM) + " --quiet --out '" + out.string() + "'" + extra;
  for (const std::string& in : inputs) command += " --in '" + in + "'";
  command += " >/dev/null 2>" + (out.parent_path() / "stderr.txt").string();
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

class ReportOnSmoke : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(fs::exists(kRuns / "report" / "out.h5"))
        << "run the fixture first: ctest -R SmokePipeline (it fills " << kStore << ")";
    dir_ = fs::temp_directory_path() / ("triax-report-test-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

// The series each figure must show, worked out from the smoke pipeline's
// design (pipeline/smoke.yaml: f_c 0 and 0.1, 50-400 kPa) and its fit.
std::map<std::string, std::size_t> expected_series(const std::string& fit_h5) {
  const std::size_t eq9 = io::list_groups(fit_h5, "/eq9").size();
  const bool eq10 = io::read_quantity(fit_h5, "eq10_fitted").at(0) != 0;
  std::map<std::string, std::size_t> e = {
      {"fig03_wall_and_contact_stress", 4},  // f_c = 0.1 at 200 kPa: q and p, walls and contacts
      {"fig05_void_ratio", 2},           {"fig07_skeleton_void_ratio", 2},
      {"fig08_fines_rattlers", 1},       // f_c = 0 has no fines
      {"fig09_void_ratios_vs_fines", 4},  // e, e* at 50 and 400 kPa
      {"fig06_coordination", 2},         // a micro run per f_c
      {"fig10_stress_ratio_50kpa", 4},    // 20 kPa -> 50: 2 f_c x 2 panels
      {"fig10_stress_ratio_200kpa", 4},
      {"fig12_peak_stress_ratio", 2 + eq9},
      {"fig14_subnetworks_fc10_50kpa", 6},  // all, CC, CF, FF, walls + f_c = 0
      {"fig14_subnetworks_fc10_200kpa", 6},
      {"fig15_subnetworks_at_peak", 8},  // CC, CF, FF of f_c = 0.1, ratio and share, + the paper's
  };
  if (eq9 > 0) e["fig17_eq9_parameters"] = 4 + (eq10 ? 2 : 0);
  if (eq10) e["fig18_eq10_surface"] = 2;
  return e;
}

TEST_F(ReportOnSmoke, TheRunnersReportHasEveryFigureWithItsSeries) {
  const fs::path report = kRuns / "report" / "out";
  const std::string h5 = (kRuns / "report" / "out.h5").string();
  const std::map<std::string, std::size_t> expected = expected_series((kRuns / "fit" / "out.h5").string());
  const std::vector<std::string> names = io::read_string_array_attribute(h5, "/figures", "names");
  const std::vector<double> series = io::read_quantity(h5, "/figures/series");
  ASSERT_EQ(names.size(), series.size());
  std::map<std::string, std::size_t> drawn;
  for (std::size_t i = 0; i < names.size(); ++i) drawn[names[i]] = static_cast<std::size_t>(series[i]);
  EXPECT_EQ(drawn, expected);
  const std::string md = text_of(report / "report.md"), html = text_of(report / "report.html");
  // peaks.csv: every test's peak, readable as a reference (and by triax-fit).
  const std::vector<ReferencePeak> peaks = parse_reference_peaks(text_of(report / "peaks.csv"), "peaks.csv");
  const std::vector<double> fitted = io::read_quantity((kRuns / "fit" / "out.h5").string(), "/peaks/peak_stress_ratio");
  ASSERT_EQ(peaks.size(), fitted.size());
  for (std::size_t i = 0; i < peaks.size(); ++i) EXPECT_EQ(peaks[i].peak_stress_ratio, fitted[i]) << i;
  for (const auto& [name, count] : expected) {
    for (const char* ext : {".svg", ".png", ".gp"}) {
      const fs::path file = report / "figures" / (name + ext);
      ASSERT_TRUE(fs::exists(file)) << file;
      EXPECT_GT(fs::file_size(file), 200u) << file;
    }
    EXPECT_EQ(svg_series_count(text_of(report / "figures" / (name + ".svg"))), count) << name;
    EXPECT_NE(md.find("figures/" + name + ".svg"), std::string::npos) << name;
    EXPECT_NE(html.find("figures/" + name + ".svg"), std::string::npos) << name;
  }
  EXPECT_EQ(text_of(report / "figures" / "fig05_void_ratio.png").substr(1, 3), "PNG");
  for (const char* table : {"Specimens beside Table 3", "Peak stress ratios of this run", "Numbers the paper quotes",
                            "Eq. 10 beside the published fit", "Inputs (provenance)"})
    EXPECT_NE(md.find(table), std::string::npos) << table;
}

TEST_F(ReportOnSmoke, NumbersComeFromTheirArtifacts) {
  const std::string h5 = (kRuns / "report" / "out.h5").string();
  // /peaks holds each test's peak: compare with the shear artifacts.
  const std::vector<double> fines = io::read_quantity(h5, "/peaks/fines_content"),
                            pressure = io::read_quantity(h5, "/peaks/confining_pressure_kpa"),
                            peak = io::read_quantity(h5, "/peaks/peak_stress_ratio");
  ASSERT_EQ(peak.size(), 8u);  // 2 f_c x 4 pressures
  for (std::size_t i = 0; i < peak.size(); ++i) {
    char id[64];
    std::snprintf(id, sizeof id, "shear[f=%.1f,p=%g]", fines[i], pressure[i]);  // the ids of smoke.yaml
    const std::string shear = (kRuns / id / "out.h5").string();
    EXPECT_EQ(peak[i], io::read_quantity(shear, "peak_stress_ratio").at(0)) << id;
  }
  // Table 3's e0 beside the pack at 10 kPa (the pack's pressure in smoke).
  const std::vector<double> run = io::read_quantity(h5, "/compared/run");
  const std::vector<std::string> quantities = io::read_string_array_attribute(h5, "/compared", "quantities");
  ASSERT_EQ(quantities.at(1), "initial_void_ratio");
  const double pack_pressure = io::read_quantity((kRuns / "pack[f=0.1]" / "out.h5").string(), "confining_pressure")[0];
  if (std::abs(pack_pressure - 10e3) < 1) {
    EXPECT_EQ(run.at(2), io::read_quantity((kRuns / "pack[f=0.1]" / "out.h5").string(), "void_ratio")[0]);
  }
  EXPECT_EQ(io::read_quantity(h5, "/published_eq10@A").at(0), -0.274);
}

// report.layout: convergence on the smoke shears: every test its own group
// (one rate and cell each), the numbers from the artifacts, nothing to draw
// and the page saying so; other artifacts and layouts refused by name.
TEST_F(ReportOnSmoke, TheConvergenceLayoutReadsShearTestsOnly) {
  std::vector<std::string> shears;
  for (const std::string& path : smoke_artifacts())
    if (path.find("/shear[") != std::string::npos) shears.push_back(path);
  ASSERT_EQ(shears.size(), 8u);
  ASSERT_EQ(run_report(shears, dir_ / "c", " --set report.layout=convergence"), 0) << text_of(dir_ / "stderr.txt");
  const std::string h5 = (dir_ / "c" / "report.h5").string();
  EXPECT_EQ(io::read_quantity(h5, "/groups/peak_stress_ratio").size(), 8u);
  const std::vector<double> peak = io::read_quantity(h5, "/runs/peak_stress_ratio");
  const std::vector<double> input = io::read_quantity(h5, "/runs/input");
  ASSERT_EQ(peak.size(), 8u);
  for (std::size_t i = 0; i < peak.size(); ++i) {
    const std::string& shear = shears.at(static_cast<std::size_t>(input[i]));
    EXPECT_EQ(peak[i], io::read_quantity(shear, "peak_stress_ratio").at(0)) << shear;
    // At a given rate, the inertial number is the largest the test recorded.
    EXPECT_EQ(io::read_quantity(h5, "/runs/inertial_number")[i], io::read_quantity(shear, "max_inertial_number").at(0));
  }
  EXPECT_NE(text_of(dir_ / "c" / "report.md").find("convergence_rate: no specimen"), std::string::npos);
  std::vector<std::string> with_pack = shears;
  with_pack.push_back((kRuns / "pack[f=0.1]" / "out.h5").string());
  EXPECT_EQ(run_report(with_pack, dir_ / "d", " --set report.layout=convergence"), 2);
  EXPECT_NE(text_of(dir_ / "stderr.txt").find("reads triax-shear artifacts only"), std::string::npos)
      << text_of(dir_ / "stderr.txt");
  EXPECT_EQ(run_report(shears, dir_ / "d", " --set report.layout=poster"), 2);
  EXPECT_NE(text_of(dir_ / "stderr.txt").find("report.layout"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir_ / "d"));
}

TEST_F(ReportOnSmoke, EveryXdmfInTheStoreOpens) {
  std::size_t checked = 0;
  for (const auto& entry : fs::directory_iterator(kRuns))
    for (const auto& file : fs::directory_iterator(entry.path()))
      if (file.path().extension() == ".xdmf") {
        const std::vector<std::string> problems = io::testing::xdmf_problems(file.path());
        EXPECT_TRUE(problems.empty()) << io::testing::xdmf_problem_text(problems);
        ++checked;
      }
  EXPECT_GE(checked, 2u + 2u + 8u + 2u) << "pack, consolidate, shear and micro each write one";
}

TEST_F(ReportOnSmoke, RerunsAreByteIdenticalAndTheFolderFormWorks) {
  const std::vector<std::string> inputs = smoke_artifacts();
  ASSERT_EQ(inputs.size(), 2u + 2u + 8u + 2u + 1u);
  ASSERT_EQ(run_report(inputs, dir_ / "a"), 0) << text_of(dir_ / "stderr.txt");
  ASSERT_EQ(run_report(inputs, dir_ / "b.h5"), 0) << text_of(dir_ / "stderr.txt");
  EXPECT_EQ(text_of(dir_ / "a" / "report.h5"), text_of(dir_ / "b.h5"));
  // Its provenance names every input by its data hash, as every artifact's does.
  std::vector<std::string> hashes;
  for (const std::string& input : inputs) hashes.push_back(io::data_hash(input));
  EXPECT_EQ(io::read_provenance((dir_ / "b.h5").string()).input_hashes, hashes);
  EXPECT_EQ(text_of(dir_ / "a" / "report.md"), text_of(dir_ / "b" / "report.md"));
  for (const auto& f : fs::directory_iterator(dir_ / "a" / "figures"))
    if (f.path().extension() != ".png") {  // PNG bytes: see README (cairo)
      EXPECT_EQ(text_of(f.path()), text_of(dir_ / "b" / "figures" / f.path().filename())) << f.path();
    }
  // A second run replaces the folder whole: no temporary or old folder left.
  ASSERT_EQ(run_report(inputs, dir_ / "a"), 0);
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir_)) ++entries;
  EXPECT_EQ(entries, 4u) << "a, b, b.h5 and stderr.txt";
}

TEST_F(ReportOnSmoke, BadInputIsRefusedAndTheOldReportStays) {
  const std::vector<std::string> inputs = smoke_artifacts();
  ASSERT_EQ(run_report(inputs, dir_ / "r"), 0);
  const std::string before = text_of(dir_ / "r" / "report.h5");
  // Not an artifact; a test twice; a key out of range; an unknown key.
  EXPECT_EQ(run_report({std::string(TRIAX_SMOKE_PIPELINE)}, dir_ / "r"), 2);
  std::vector<std::string> twice = inputs;
  twice.push_back((kRuns / "shear[f=0.1,p=100]" / "out.h5").string());
  EXPECT_EQ(run_report(twice, dir_ / "r"), 2);
  EXPECT_NE(text_of(dir_ / "stderr.txt").find("a second shear test"), std::string::npos) << text_of(dir_ / "stderr.txt");
  EXPECT_EQ(run_report(inputs, dir_ / "r", " --set report.subnetwork_fines=[1.5]"), 2);
  EXPECT_NE(text_of(dir_ / "stderr.txt").find("report.subnetwork_fines"), std::string::npos);
  EXPECT_EQ(run_report(inputs, dir_ / "r", " --set report.colour=red"), 2);
  EXPECT_EQ(text_of(dir_ / "r" / "report.h5"), before);
  // Without gnuplot: exit 1 and the install hint, nothing replaced.
  ASSERT_EQ(::setenv("TRIAX_GNUPLOT", "/nonexistent/gnuplot", 1), 0);
  EXPECT_EQ(run_report(inputs, dir_ / "r"), 1);
  ::unsetenv("TRIAX_GNUPLOT");
  EXPECT_NE(text_of(dir_ / "stderr.txt").find("TRIAX_GNUPLOT"), std::string::npos) << text_of(dir_ / "stderr.txt");
  EXPECT_EQ(text_of(dir_ / "r" / "report.h5"), before);
  // report.figures=false: the tables without gnuplot.
  EXPECT_EQ(run_report(inputs, dir_ / "t", " --set report.figures=false"), 0);
  EXPECT_TRUE(fs::exists(dir_ / "t" / "report.md"));
  EXPECT_TRUE(fs::is_empty(dir_ / "t" / "figures"));
}

// A folder that is not an earlier report is the user's: refused (exit 2)
// before any work and left as it was, in both --out forms; an earlier report
// is replaced, and a trailing slash names the same folder (issue 16, 1 and 5).
TEST_F(ReportOnSmoke, AUsersFolderIsNeverReplacedAndATrailingSlashWorks) {
  const std::vector<std::string> inputs = smoke_artifacts();
  fs::create_directories(dir_ / "proj" / "src");
  { std::ofstream(dir_ / "proj" / "thesis.tex") << "x\n"; }
  EXPECT_EQ(run_report(inputs, dir_ / "proj", " --set report.figures=false"), 2);
  EXPECT_NE(text_of(dir_ / "stderr.txt").find("not an earlier triax report"), std::string::npos)
      << text_of(dir_ / "stderr.txt");
  EXPECT_EQ(run_report(inputs, dir_ / "proj.h5", " --set report.figures=false"), 2);
  EXPECT_EQ(text_of(dir_ / "proj" / "thesis.tex"), "x\n");
  EXPECT_TRUE(fs::is_directory(dir_ / "proj" / "src"));
  EXPECT_FALSE(fs::exists(dir_ / "proj.h5"));
  // "r/" twice: new, then an earlier report replaced.
  // (run_report would put its stderr.txt inside "r/": the command by hand)
  std::string command = std::string(TRIAX_REPORT_PROGRAM) + " --quiet --set report.figures=false --out '" +
                        (dir_ / "r").string() + "/'";
  for (const std::string& in : inputs) command += " --in '" + in + "'";
  command += " >/dev/null 2>" + (dir_ / "stderr.txt").string();
  for (int run = 0; run < 2; ++run) {
    const int status = std::system(command.c_str());
    ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << text_of(dir_ / "stderr.txt");
  }
  EXPECT_TRUE(fs::exists(dir_ / "r" / "report.html"));
  EXPECT_FALSE(fs::exists(dir_ / "r" / "r"));
}

}  // namespace
}  // namespace triax::report
