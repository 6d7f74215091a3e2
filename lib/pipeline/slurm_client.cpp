#include "pipeline/slurm_client.hpp"

#include <algorithm>
#include <cctype>
#include <set>
#include <sstream>

#include "core/process.hpp"
#include "core/text.hpp"

namespace triax::pipeline {
namespace {

std::string trimmed(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r' || text.back() == ' ')) text.pop_back();
  std::size_t start = 0;
  while (start < text.size() && text[start] == ' ') ++start;
  return text.substr(start);
}


std::string failure(const std::vector<std::string>& argv, const CommandResult& result) {
  std::string text = argv.front() + " failed (exit " + std::to_string(result.exit_code) + ")";
  const std::string err = trimmed(result.err);
  if (!err.empty()) text += ": " + err;
  return text;
}

}  // namespace

CommandResult ProcessCommandRunner::run(const std::vector<std::string>& argv, const std::string& input) {
  if (argv.empty()) throw std::invalid_argument("ProcessCommandRunner::run: no command");
  core::ChildSetup setup;
  setup.program = argv.front();
  setup.arguments.assign(argv.begin() + 1, argv.end());
  setup.search_path = true;
  const core::CapturedRun run = core::run_captured(setup, input, false);
  return CommandResult{run.exit.exit_code, run.out, run.err};
}

bool is_live(const std::string& state) {
  static const std::set<std::string> ended = {"COMPLETED", "FAILED",    "CANCELLED", "TIMEOUT",  "OUT_OF_MEMORY",
                                              "NODE_FAIL", "PREEMPTED", "BOOT_FAIL", "DEADLINE", "REVOKED",
                                              "SPECIAL_EXIT", "UNKNOWN"};
  // "CANCELLED by 0" is how scontrol may write it.
  const std::string word = state.substr(0, state.find(' '));
  return ended.count(word) == 0;
}

std::string SlurmClient::submit(const std::vector<std::string>& sbatch_arguments, const std::string& script) {
  std::vector<std::string> argv = {"sbatch", "--parsable"};
  argv.insert(argv.end(), sbatch_arguments.begin(), sbatch_arguments.end());
  const CommandResult result = runner_.run(argv, script);
  if (result.exit_code != 0) throw SlurmError(failure(argv, result));
  // --parsable: "JOBID" or "JOBID;CLUSTER".
  std::string id = trimmed(result.out);
  id = id.substr(0, id.find(';'));
  if (id.empty() || !std::all_of(id.begin(), id.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); }))
    throw SlurmError("sbatch gave no job id (it printed '" + trimmed(result.out) + "')");
  return id;
}

std::map<std::string, std::string> scontrol_fields(const std::string& line) {
  std::map<std::string, std::string> fields;
  std::istringstream words(line);
  for (std::string word; words >> word;) {
    const auto equals = word.find('=');
    if (equals == std::string::npos || equals == 0) continue;
    fields.emplace(word.substr(0, equals), word.substr(equals + 1));
  }
  return fields;
}

std::map<std::string, JobState> SlurmClient::states(const std::vector<std::string>& job_ids) {
  std::map<std::string, JobState> found;
  if (job_ids.empty()) return found;
  // Any state, so that recently ended jobs are listed too (MinJobAge).
  const CommandResult queue =
      runner_.run({"squeue", "--noheader", "--states=all", "--format=%i|%T|%r", "--jobs=" + core::joined(job_ids, ",")}, "");
  if (queue.exit_code == 0) {
    std::istringstream lines(queue.out);
    for (std::string line; std::getline(lines, line);) {
      const auto first = line.find('|');
      const auto second = line.find('|', first == std::string::npos ? first : first + 1);
      if (first == std::string::npos || second == std::string::npos) continue;
      const std::string id = trimmed(line.substr(0, first));
      if (std::find(job_ids.begin(), job_ids.end(), id) == job_ids.end()) continue;
      JobState state{trimmed(line.substr(first + 1, second - first - 1)), trimmed(line.substr(second + 1)), ""};
      if (state.reason == "None") state.reason.clear();
      found[id] = state;
    }
  }
  for (const std::string& id : job_ids) {
    // Jobs squeue no longer lists, and failed ones: scontrol gives the
    // exit code too.
    if (const auto listed = found.find(id);
        listed != found.end() && (is_live(listed->second.state) || listed->second.state == "COMPLETED"))
      continue;
    const CommandResult shown = runner_.run({"scontrol", "show", "job", "-o", id}, "");
    if (shown.exit_code != 0) continue;
    const std::map<std::string, std::string> fields = scontrol_fields(shown.out);
    const auto state = fields.find("JobState");
    if (state == fields.end()) continue;
    JobState job{state->second, "", ""};
    if (const auto reason = fields.find("Reason"); reason != fields.end() && reason->second != "None")
      job.reason = reason->second;
    if (const auto code = fields.find("ExitCode"); code != fields.end()) job.exit_code = code->second;
    found[id] = job;
  }
  return found;
}

void SlurmClient::cancel(const std::vector<std::string>& job_ids) {
  if (job_ids.empty()) return;
  std::vector<std::string> argv = {"scancel"};
  argv.insert(argv.end(), job_ids.begin(), job_ids.end());
  const CommandResult result = runner_.run(argv, "");
  if (result.exit_code != 0) throw SlurmError(failure(argv, result));
}


}  // namespace triax::pipeline
