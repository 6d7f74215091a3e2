#include "stage/fit_stage.hpp"

#include <cstdio>
#include <iostream>

#include "core/input_error.hpp"
#include "fit/failure_criteria.hpp"
#include "fit/fit_artifact.hpp"
#include "fit/fit_text.hpp"
#include "fit/peaks.hpp"
#include "io/artifact_file.hpp"
#include "io/text_file.hpp"
#include "stage/program.hpp"
#include "stage/stage_run.hpp"

namespace triax::stage {
namespace {

constexpr const char* kProgram = "triax-fit";

}  // namespace

std::string fit_yaml_path_for(const std::string& out_path) { return io::sibling_path(out_path, ".yaml"); }

int run_fit_stage(const StageOptions& options) {
  use_threads(options.threads);  // nothing here is parallel; accepted as every stage does
  io::Config config = load_config(options.config_path, options.sets);
  fit::FitSettings settings;
  settings.fines_content_tolerance =
      config.get_double("fit.fines_content_tolerance", 0.01, io::Range{0.0, 0.5, true, false});
  settings.require_eq10 = config.get_bool("fit.require_eq10", false);
  const std::string undetermined = config.get_string("fit.undetermined", "error");
  if (undetermined == "skip")
    settings.undetermined = fit::Undetermined::skip;
  else if (undetermined != "error")
    throw InputError("fit.undetermined = \"" + undetermined + "\": expected \"error\" or \"skip\"");
  config.require_all_used(other_sections({"fit"}, /*reads_engine=*/false));
  if (options.inputs.empty())
    throw InputError("--in: triax-fit needs at least one input (shear artifacts or CSVs of peaks)");
  check_output_path(options.out, "the fitted criteria (HDF5)", options.inputs);

  std::vector<fit::Peak> peaks;
  for (std::size_t k = 0; k < options.inputs.size(); ++k) {
    std::vector<fit::Peak> more = fit::read_peaks(options.inputs[k], k);
    peaks.insert(peaks.end(), more.begin(), more.end());
  }
  // Peaks name their inputs by place (--in[k]); a refusal lists the paths.
  const fit::FailureCriteriaFit result = [&] {
    try {
      return fit::fit_failure_criteria(std::move(peaks), settings);
    } catch (const InputError& e) {
      std::string legend;
      for (std::size_t k = 0; k < options.inputs.size(); ++k)
        legend += "\n  " + fit::input_label(k) + " = " + options.inputs[k];
      throw InputError(std::string(e.what()) + legend);
    }
  }();
  for (const fit::Eq9Undetermined& u : result.eq9_undetermined)
    std::cerr << kProgram << ": warning: " << u.reason << "; skipped (fit.undetermined = skip)\n";
  if (!result.eq10)
    std::cerr << kProgram << ": warning: " << result.eq10_skipped
              << (result.eq9.empty() ? "; nothing is fitted\n" : "; only Eq. 9 is fitted\n");

  const std::string yaml_path = fit_yaml_path_for(options.out);
  io::ArtifactWriter writer(options.out, make_provenance(kProgram, config, options.inputs));
  fit::write_fit_artifact(writer, result);
  // The YAML first: a reader that finds OUT finds it beside it.
  io::write_text_atomically(yaml_path, fit::fit_yaml(result));
  writer.commit();

  const std::size_t fines = result.eq9.size() + result.eq9_undetermined.size();
  std::printf("%s: wrote %s and %s: %zu peaks from %zu input%s, %zu fines content%s", kProgram,
              options.out.c_str(), yaml_path.c_str(), result.peaks.size(), options.inputs.size(),
              options.inputs.size() == 1 ? "" : "s", fines, fines == 1 ? "" : "s");
  if (!result.eq9_undetermined.empty()) std::printf(" (%zu undetermined)", result.eq9_undetermined.size());
  std::printf("\n");
  std::fputs(fit::fit_summary(result).c_str(), stdout);
  return 0;
}

}  // namespace triax::stage
