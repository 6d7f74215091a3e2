#pragma once
// The runner's own YAML files, the lock file and the golden files, share
// one shape, read and written here:
//   # COMMENT
//   runs:
//     RUN_ID: {FIELD: ..., ...}    one map per run, sorted by id
#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "pipeline/yaml_source.hpp"

namespace triax::pipeline {

struct RunsFileEntry {
  std::string id;
  SourceLocation at;            // the id's position
  std::vector<MapEntry> fields;  // only keys from the allowed list
};

// The runs of the file (none when it does not exist). `what` names the file
// in messages ("the lock file"); every error is an InputError
// "path:line:col: ...".
std::vector<RunsFileEntry> read_runs_file(const std::string& path, const std::string& what,
                                          const std::vector<std::string>& fields);

// The text: the comment, then `runs:` with a map per entry of `runs` (a
// std::map by id), its fields written by write_fields(emitter, value).
template <typename Runs, typename WriteFields>
std::string runs_file_text(const std::string& comment, const Runs& runs, WriteFields write_fields) {
  YAML::Emitter yaml;
  yaml << YAML::Comment(comment) << YAML::Newline;
  yaml << YAML::BeginMap << YAML::Key << "runs" << YAML::Value << YAML::BeginMap;
  for (const auto& [id, value] : runs) {
    yaml << YAML::Key << id << YAML::Value << YAML::BeginMap;
    write_fields(yaml, value);
    yaml << YAML::EndMap;
  }
  yaml << YAML::EndMap << YAML::EndMap;
  return std::string(yaml.c_str()) + "\n";
}

}  // namespace triax::pipeline
