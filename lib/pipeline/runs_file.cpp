#include "pipeline/runs_file.hpp"

#include <filesystem>

namespace triax::pipeline {

std::vector<RunsFileEntry> read_runs_file(const std::string& path, const std::string& what,
                                          const std::vector<std::string>& fields) {
  std::vector<RunsFileEntry> entries;
  std::error_code error;
  if (!std::filesystem::exists(path, error)) return entries;
  const SourceLocation file_at{path, 0, 0};
  const SourceNode root{load_yaml_file(path, file_at), path};
  const std::vector<MapEntry> top = map_entries(root, file_at, what);
  require_known_keys(top, {"runs"});
  for (const MapEntry& runs : top) {
    for (const MapEntry& run : map_entries(runs.value, runs.key_at, "runs")) {
      RunsFileEntry entry{run.key, run.key_at, map_entries(run.value, run.key_at, "runs." + run.key)};
      require_known_keys(entry.fields, fields);
      entries.push_back(std::move(entry));
    }
  }
  return entries;
}

}  // namespace triax::pipeline
