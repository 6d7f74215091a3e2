#include "stage/report_stage.hpp"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "core/input_error.hpp"
#include "io/artifact_file.hpp"
#include "io/config.hpp"
#include "io/text_file.hpp"
#include "report/convergence.hpp"
#include "report/gnuplot.hpp"
#include "report/published.hpp"
#include "report/report_artifact.hpp"
#include "report/report_page.hpp"
#include "report/report_tables.hpp"
#include "report/study_figures.hpp"
#include "report/study_inputs.hpp"
#include "stage/program.hpp"
#include "stage/stage_run.hpp"

namespace triax::stage {
namespace {

namespace fs = std::filesystem;
constexpr const char* kProgram = "triax-report";

struct ReportPaths {
  fs::path folder;    // the report's folder
  fs::path artifact;  // report.h5 (inside the folder, or beside it)
  bool artifact_inside = false;
};

// What the report writes in its folder, and nothing else: a folder holding
// only these (report.html among them), or nothing, is an earlier report that
// may be replaced whole; any other folder is the user's and is refused.
bool is_replaceable_report_folder(const fs::path& folder) {
  bool has_page = false;
  for (const fs::directory_entry& e : fs::directory_iterator(folder)) {
    const std::string name = e.path().filename().string();
    if (name == "report.html") has_page = true;
    if (name == "figures" && e.is_directory()) {
      for (const fs::directory_entry& f : fs::directory_iterator(e.path())) {
        const std::string ext = f.path().extension().string();
        if (!f.is_regular_file() || (ext != ".svg" && ext != ".png" && ext != ".gp")) return false;
      }
    } else if (!e.is_regular_file() ||
               (name != "report.html" && name != "report.md" && name != "report.h5" && name != "peaks.csv")) {
      return false;
    }
  }
  return has_page || fs::is_empty(folder);
}

void refuse_foreign_folder(const fs::path& folder, const std::string& out) {
  if (!fs::exists(folder)) return;
  if (!fs::is_directory(folder)) throw InputError("--out " + out + ": " + folder.string() + " exists and is not a folder");
  if (!is_replaceable_report_folder(folder))
    throw InputError("--out " + out + ": the folder " + folder.string() +
                     " exists and is not an earlier triax report (it holds files the report does not write); "
                     "the report replaces its folder whole, so give a new or empty folder, or an earlier report's");
}

ReportPaths report_paths(const std::string& out) {
  if (out.empty()) throw InputError("--out: give the report's folder (or NAME.h5: NAME/ is written beside it)");
  fs::path path(out);
  // "report/" is "report" (a root "/" is its own parent: stop there)
  while (path.filename().empty() && path.has_parent_path() && path.parent_path() != path) path = path.parent_path();
  if (path.extension() == ".h5") {
    check_output_path(out, "the report's numbers (HDF5)");
    const fs::path folder(io::sibling_path(out, ""));
    refuse_foreign_folder(folder, out);
    return {folder, path, false};
  }
  const fs::path parent = path.parent_path().empty() ? fs::path(".") : path.parent_path();
  if (!fs::is_directory(parent)) throw InputError("--out " + out + ": the folder " + parent.string() + " does not exist");
  refuse_foreign_folder(path, out);
  return {path, path / "report.h5", true};
}

// Replace `target` (a folder, maybe absent) by `ready` in two renames, so
// that a reader sees the old report or the new one, never a mixture.
void move_into_place(const fs::path& ready, const fs::path& target) {
  const fs::path old = target.string() + ".old-" + std::to_string(::getpid());
  const bool had_one = fs::exists(target);
  if (had_one) fs::rename(target, old);
  fs::rename(ready, target);
  if (had_one) fs::remove_all(old);
}

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The summary paragraphs: what was read and how this run differs in scale.
std::vector<std::string> summary(const report::StudyInputs& study, const report::FigurePlan& plan) {
  std::vector<std::string> s;
  s.push_back("This report sets a triax run beside the study (../shared/paper, with PHYSICS.md's corrections): " +
              std::to_string(study.files.size()) + " artifacts read (" + std::to_string(study.packs.size()) +
              " packs, " + std::to_string(study.consolidations.size()) + " consolidations, " +
              std::to_string(study.shears.size()) + " shear tests, " + std::to_string(study.micros.size()) +
              " micro-analyses, " + (study.fit ? "1 fit" : "no fit") + "), " + std::to_string(plan.figures.size()) +
              " figures drawn.");
  long largest = 0;
  for (const report::ConsolidationRun& c : study.consolidations) largest = std::max(largest, c.coarse + c.fine);
  if (largest > 0 && largest < 10000)
    s.push_back("The specimens here hold at most " + std::to_string(largest) +
                " particles, against 14,169 to 41,489 in the study (Table 3): numbers from such small cells "
                "scatter, and the comparison is of trends and orders of magnitude, not of digits.");
  std::string xdmf;
  for (const report::MicroRun& m : study.micros) {
    const std::string path = io::sibling_path(m.path, ".xdmf");
    if (fs::exists(path)) xdmf += (xdmf.empty() ? "" : ", ") + path;
  }
  if (!xdmf.empty())
    s.push_back("The states open in ParaView, spheres coloured by radius, fraction or coordination and force chains "
                "as lines (Glyph and Tube filters): " +
                xdmf + ".");
  s.push_back("Numbers of this run are followed by [k]: --in[k] in the inputs table, with its hash and the "
              "version of the program that wrote it. The paper's numbers come from " +
              report::published().origin + ".");
  return s;
}

// What either layout hands to publish(): the page (its figures not yet
// drawn) and how to write report.h5 once the drawn figures are known.
struct ReportContent {
  report::ReportPage page;
  std::function<void(io::ArtifactWriter&, const std::vector<report::Figure>&)> write_artifact;
  std::vector<std::pair<std::string, std::string>> files;  // name and text, beside report.md (peaks.csv)
};

// Draws the figures (when `gnuplot` is given), writes the page and
// report.h5 into a temporary folder and moves it into place whole.
void publish(const StageOptions& options, const io::Config& config, const ReportPaths& paths, ReportContent content,
             const std::string& gnuplot) {
  report::ReportPage& page = content.page;
  const fs::path temp = paths.folder.string() + ".tmp-" + std::to_string(::getpid());
  fs::remove_all(temp);
  fs::create_directories(temp / "figures");
  try {
    if (!gnuplot.empty()) {
      for (std::size_t i = 0; i < page.figures.size(); ++i) {
        const report::Figure& f = page.figures[i];
        if (!options.quiet)
          std::fprintf(stderr, "%s: [%zu/%zu] %s (%zu series)\n", kProgram, i + 1, page.figures.size(), f.name.c_str(),
                       f.series.size());
        report::draw(f, temp / "figures", gnuplot);
        const std::size_t drawn = report::svg_series_count(read_file(temp / "figures" / (f.name + ".svg")));
        if (drawn != f.series.size())
          throw std::runtime_error(f.name + ".svg shows " + std::to_string(drawn) + " series of " +
                                   std::to_string(f.series.size()));
      }
    } else {
      page.figures.clear();
      page.not_drawn.push_back("every figure: report.figures is false");
    }
    io::write_text_atomically((temp / "report.md").string(), report::page_markdown(page));
    io::write_text_atomically((temp / "report.html").string(), report::page_html(page));
    for (const auto& [name, text] : content.files) io::write_text_atomically((temp / name).string(), text);

    io::ArtifactWriter writer((paths.artifact_inside ? temp / "report.h5" : paths.artifact).string(),
                              make_provenance(kProgram, config, options.inputs));
    content.write_artifact(writer, page.figures);
    if (paths.artifact_inside) {
      writer.commit();
      move_into_place(temp, paths.folder);
    } else {
      // The folder first: a reader (the runner) that finds NAME.h5 finds NAME/ beside it.
      move_into_place(temp, paths.folder);
      writer.commit();
    }
  } catch (...) {
    std::error_code ignored;
    fs::remove_all(temp, ignored);
    throw;
  }
  std::printf("%s: wrote %s (%zu figures, %zu tables) and %s\n", kProgram, (paths.folder / "report.html").c_str(),
              page.figures.size(), page.tables.size(), paths.artifact.c_str());
  for (const std::string& n : page.not_drawn) std::printf("  not drawn: %s\n", n.c_str());
}

// The study layout: the paper's figures and comparison tables.
ReportContent study_content(io::Config& config, const StageOptions& options, double tolerance) {
  report::FigureSettings settings;
  settings.curve_pressures_kpa = config.get_double_list("report.curve_pressures_kpa", settings.curve_pressures_kpa,
                                                        io::Range{0, 1e9, false, true}, false);
  settings.subnetwork_fines =
      config.get_double_list("report.subnetwork_fines", settings.subnetwork_fines, io::Range{0, 1, true, false}, false);
  settings.coordination_pressure_kpa = config.get_double("report.coordination_pressure_kpa",
                                                         settings.coordination_pressure_kpa, io::Range{0, 1e9, false, true});
  config.require_all_used(other_sections({"report"}, /*reads_engine=*/false));
  if (settings.curve_pressures_kpa.empty()) throw InputError("report.curve_pressures_kpa: give at least one pressure");
  if (settings.subnetwork_fines.empty()) throw InputError("report.subnetwork_fines: give at least one fines content");

  const report::Published& published = report::published();
  auto study = std::make_shared<report::StudyInputs>(report::read_study_inputs(options.inputs, tolerance));
  const report::FigurePlan plan = report::study_figures(*study, published, settings);
  auto tables = std::make_shared<report::ReportTables>(report::report_tables(*study, published, tolerance));
  ReportContent c;
  c.page.title = "triax report";
  c.page.summary = summary(*study, plan);
  c.page.tables = tables->tables;
  c.page.figures = plan.figures;
  c.page.not_drawn = plan.not_drawn;
  c.files = {{"peaks.csv", report::peaks_csv(*study)}};
  c.write_artifact = [study, tables, &published](io::ArtifactWriter& w, const std::vector<report::Figure>& figures) {
    report::write_report_artifact(w, *study, *tables, figures, published);
  };
  return c;
}

// The convergence layout: tests that differ in rate or cell, side by side.
ReportContent convergence_content(io::Config& config, const StageOptions& options, double tolerance) {
  config.require_all_used(other_sections({"report"}, /*reads_engine=*/false));
  std::vector<report::InputArtifact> files;
  auto runs = std::make_shared<std::vector<report::ConvergenceRun>>(report::read_convergence_runs(options.inputs, files));
  auto groups = std::make_shared<std::vector<report::ConvergenceGroup>>(report::group_convergence_runs(*runs, tolerance));
  report::ConvergencePlan plan = report::convergence_plan(*runs, *groups, files);
  ReportContent c;
  c.page.title = "triax convergence report";
  c.page.summary = {"The same tests at several inertial numbers or cell sizes (" + std::to_string(runs->size()) +
                        " triax-shear artifacts in " + std::to_string(groups->size()) +
                        " groups): where the peak stress ratio stops moving tells how fast and how small a run "
                        "may be and still give the study's numbers (README, \"How close to the paper\").",
                    "The table of every test gives each its [k]: --in[k] in the inputs table, with its hash and the "
                    "version of the program that wrote it."};
  c.page.tables = std::move(plan.tables);
  c.page.figures = std::move(plan.figures);
  c.page.not_drawn = std::move(plan.not_drawn);
  c.write_artifact = [runs, groups](io::ArtifactWriter& w, const std::vector<report::Figure>& figures) {
    report::write_convergence_artifact(w, *runs, *groups, figures);
  };
  return c;
}

}  // namespace

int run_report_stage(const StageOptions& options) {
  (void)use_threads(options.threads);  // serial; validated like every stage's
  io::Config config = load_config(options.config_path, options.sets);
  const std::string layout = config.get_string("report.layout", "study");
  if (layout != "study" && layout != "convergence")
    throw InputError(config.source() + " (or --set): report.layout is '" + layout +
                     "'; expected study (the paper's figures) or convergence (tests differing in rate or cell)");
  const double tolerance =
      config.get_double("report.fines_content_tolerance", 0.01, io::Range{0.0, 0.5, true, false});
  const bool draw = config.get_bool("report.figures", true);
  if (options.inputs.empty()) throw InputError("--in: triax-report needs the study's artifacts");
  const ReportPaths paths = report_paths(options.out);
  const std::string gnuplot = draw ? report::find_gnuplot() : std::string();  // fail before any work
  ReportContent content = layout == "study" ? study_content(config, options, tolerance)
                                            : convergence_content(config, options, tolerance);
  publish(options, config, paths, std::move(content), gnuplot);
  return 0;
}

}  // namespace triax::stage
