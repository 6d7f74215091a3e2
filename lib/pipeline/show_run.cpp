#include "pipeline/show_run.hpp"

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include "core/input_error.hpp"
#include "io/artifact_file.hpp"
#include "pipeline/lock_file.hpp"
#include "pipeline/status.hpp"
#include "pipeline/store.hpp"

namespace triax::pipeline {
namespace {

namespace fs = std::filesystem;

std::string indented(const std::string& text, const std::string& prefix) {
  std::istringstream in(text);
  std::string line, out;
  while (std::getline(in, line)) out += prefix + line + "\n";
  return out;
}

// The files of a store entry, sorted (out.h5, its XDMF view, the logs).
std::string files_of(const std::string& dir) {
  std::vector<std::string> names;
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(dir, error)) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : ", ") + name;
  return text;
}

class Shower {
 public:
  Shower(const Plan& plan, const Store& store, const std::vector<RunStatus>& statuses, std::ostream& out)
      : store_(store), out_(out) {
    for (const PlannedRun& run : plan.runs) runs_[run.id] = &run;
    for (const RunStatus& s : statuses) statuses_[s.id] = &s;
  }

  // The run at `depth`; `recorded` is the hash its reader's provenance gave
  // for it (empty for the run asked about).
  void show(const std::string& id, int depth, const std::string& recorded) {
    const std::string pad(static_cast<std::size_t>(2 * depth), ' ');
    const PlannedRun& run = *runs_.at(id);
    const RunStatus& status = *statuses_.at(id);
    out_ << pad << id << "  " << describe(status, /*in_full=*/true) << "\n";
    const std::string more = pad + "  ";
    if (!shown_.insert(id).second) {
      out_ << more << "(shown above)\n";
      return;
    }
    out_ << more << "stage:    " << run.stage << " (" << run.where.file << ":" << run.where.line << ")\n";
    std::vector<std::string> input_hashes;
    if (status.state == RunState::fresh) {
      const std::string output = store_.output_path(status.key.key);
      const io::Provenance p = io::read_provenance(output);
      input_hashes = p.input_hashes;
      out_ << more << "program:  " << p.program << ", version " << p.program_version << " (executable hash "
           << status.key.program_hash << ")\n";
      out_ << more << "key:      " << status.key.key << "\n";
      out_ << more << "output:   " << output << " (data hash " << status.output_hash << ")\n";
      if (!recorded.empty())
        out_ << more << "          "
             << (recorded == status.output_hash ? "(the hash its reader's provenance recorded)"
                                                : "NOT the hash its reader's provenance recorded, " + recorded)
             << "\n";
      out_ << more << "files:    " << files_of(store_.entry_dir(status.key.key)) << "\n";
      out_ << more << "config (as resolved by " << p.program << "):\n" << indented(p.parameters_yaml, more + "  ");
    } else {
      out_ << more << "program:  " << run.program << " (not run: what the pipeline file asks for)\n";
      out_ << more << "config (before the program resolves it):\n" << indented(run.config_yaml, more + "  ");
    }
    if (run.inputs.empty()) return;
    out_ << more << "inputs:\n";
    for (std::size_t k = 0; k < run.inputs.size(); ++k)
      show(run.inputs[k], depth + 2, k < input_hashes.size() ? input_hashes[k] : std::string());
  }

 private:
  const Store& store_;
  std::ostream& out_;
  std::map<std::string, const PlannedRun*> runs_;
  std::map<std::string, const RunStatus*> statuses_;
  std::set<std::string> shown_;  // a run read by two of the inputs is shown once
};

}  // namespace

int show_run(const Plan& plan, const Workspace& workspace, const std::string& run_id, std::ostream& out) {
  if (std::none_of(plan.runs.begin(), plan.runs.end(), [&](const PlannedRun& r) { return r.id == run_id; }))
    throw InputError(plan.file + ": no run " + run_id + " in this plan (`triax status " + plan.file +
                     "` lists the run ids)");
  const Store store(workspace.store_root);
  ProgramIdentities programs(workspace.programs);
  const std::vector<RunStatus> statuses =
      survey(plan, runs_for_targets(plan, {run_id}), store, read_lock_file(lock_path_for(plan)), programs);
  Shower(plan, store, statuses, out).show(run_id, 0, "");
  out << "(store " << store.root() << ")\n";
  return 0;
}

}  // namespace triax::pipeline
