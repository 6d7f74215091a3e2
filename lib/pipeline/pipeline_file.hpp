#pragma once
// A pipeline file as written, checked for shape but not expanded: what
// load_plan (pipeline_file.cpp) reads before plan_expansion.cpp turns it
// into runs. Every name and value keeps its position for messages.
#include <map>
#include <string>
#include <vector>

#include "pipeline/plan.hpp"
#include "pipeline/substitution.hpp"
#include "pipeline/yaml_source.hpp"

namespace triax::pipeline {

// One entry of a stage's `inputs:`: a stage name, or {stage: NAME, where: {var: value}}.
struct InputDecl {
  std::string stage;
  SourceLocation where;              // the entry
  SourceLocation stage_at;           // the stage's name in it
  std::vector<MapEntry> conditions;  // `where:` entries, values before substitution
  std::string text;                  // the entry as one line, for messages
};

// One entry of a stage's `foreach:`, with its values as written. A list of
// values ({p: [10, 20]}) gives one matrix variable, named by the key; a
// list of mappings ({specimen: [{f: 0.0, n: 9}, {f: 0.05, n: 7}]}) gives
// zipped variables: each mapping is one point, its keys (f, n) vary
// together, and the entry's key (specimen) only names the group.
struct ForeachDecl {
  std::string name;  // the entry's key
  SourceLocation where;
  // The matrix variables the entry gives a run: {name} for a list of
  // values; a list of mappings' keys, in the order its first element writes them.
  std::vector<std::string> variables;
  // One row per value of the list: the values of `variables`, in their order.
  std::vector<std::vector<SourceNode>> values;
  bool zipped = false;  // a list of mappings
};

// One `set:` entry: a dotted key split at its dots, and its value.
struct SetDecl {
  std::vector<std::string> path;
  SourceLocation where;
  SourceNode value;
};

struct StageDecl {
  std::string name;
  SourceLocation where;  // the stage's key under `stages:`
  std::string program;
  std::vector<ForeachDecl> foreach;  // in the order written: the first varies slowest
  std::vector<InputDecl> inputs;
  SourceNode config;  // null when absent; from a file, its file is that file
  std::vector<SetDecl> sets;
  // `sections:`: the top-level config sections the program reads; the run
  // gets (and its key hashes) only those, so that a change to another
  // stage's section does not rerun it. Empty: every section.
  std::vector<std::string> sections;
  Resources resources;  // `resources:` {cpus, memory, time}, for a batch scheduler
};

struct PipelineFile {
  std::string path;       // as given
  std::string name;       // its stem
  std::string directory;  // its directory ("." for a bare file name)
  Variables vars;
  SourceNode config;              // the base config; null when absent
  std::vector<StageDecl> stages;  // in file order
  std::map<std::string, std::vector<CheckedQuantity>> checks;
  std::string golden_file;

  // The stage named `name`, or nullptr.
  const StageDecl* stage(const std::string& name) const;
};

// Reads the file and checks its shape: known keys, types, names, that every
// input and check names a stage, that config files exist and parse. What
// needs the matrix (run ids, input matches) is plan_expansion's, the
// stage order and its cycles stage_order's.
PipelineFile read_pipeline_file(const std::string& path);

}  // namespace triax::pipeline
