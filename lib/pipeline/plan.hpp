#pragma once
// A pipeline file expanded into concrete runs (issue 5; README "The
// pipeline"). lib/pipeline knows nothing of physics: a run is a program,
// a configuration, and the runs whose outputs it reads. This header is
// the contract between the pipeline file's parser (pipeline_file.cpp:
// load_plan) and the runner (store, lock file, executor, golden).
#include <map>
#include <string>
#include <vector>

namespace triax::pipeline {

// Where something was written in the pipeline file, for messages:
// "pipeline/smoke.yaml:12:5".
struct SourceLocation {
  std::string file;
  int line = 0;    // 1-based; 0 when unknown
  int column = 0;  // 1-based
  std::string str() const;
};

// What a stage's runs ask of a batch scheduler (the stage's `resources:`
// key; `triax run --executor slurm` gives them to sbatch). Not part of a
// run's key or configuration: a local run and a SLURM run share keys.
// Empty / 0: not asked for (the cluster's default).
struct Resources {
  int cpus = 0;        // --cpus-per-task, >= 1 when given
  std::string memory;  // --mem: "500M", "4G", "2048" (MB)
  std::string time;    // --time in a SLURM format: "30", "02:00:00", "1-12:00:00"
  bool empty() const { return cpus == 0 && memory.empty() && time.empty(); }
  bool operator==(const Resources&) const = default;
};

// One concrete run: a stage of the file at one point of its matrix.
struct PlannedRun {
  // "shear[f=0.2,p=100]": the stage's name, then its matrix variables in
  // the order the stage's foreach lists them, each as written in the file
  // (YAML scalars' text); just "fit" for a stage without foreach. A foreach
  // entry whose list holds mappings gives zipped variables, the mappings'
  // keys in the order written: "shear[f=0.05,coarse=3775,p=10]". Unique;
  // also a valid file name (no '/', no spaces).
  std::string id;
  std::string stage;    // the stage's name in the file
  std::string program;  // executable name, e.g. "triax-shear"
  // The matrix point: variable -> its value's YAML text, e.g. {"f": "0.2"}.
  std::map<std::string, std::string> matrix;
  // The complete configuration the program gets with --config, as
  // canonical YAML (maps with sorted keys, block style, numbers as written
  // in the file): the pipeline's base config merged with the stage's,
  // then its `set:` overrides applied, ${var} substituted. Equal
  // configurations give equal text, so the text can be hashed.
  std::string config_yaml;
  // The runs whose output artifacts this run reads, in the order given to
  // the program as --in arguments. Each is the id of an earlier run.
  std::vector<std::string> inputs;
  SourceLocation where;  // the stage's entry in the file
  Resources resources;   // the stage's `resources:` (not hashed)
};

// What `triax check` compares for a stage (the file's `check:` section).
struct Tolerance {
  double absolute = 0.0;
  double relative = 0.0;  // a difference passes if <= max(absolute, relative * |golden|)
};
struct CheckedQuantity {
  // "peak_stress_ratio": a numeric attribute of the artifact's root;
  // "/consolidation/void_ratio": every element of a numeric dataset;
  // "/eq10@A": attribute A of the group or dataset /eq10.
  std::string name;
  Tolerance tolerance;
};

struct Plan {
  std::string file;       // the pipeline file as given
  std::string name;       // its stem: "smoke" for pipeline/smoke.yaml
  std::string directory;  // the file's directory: relative paths in it are relative to this
  // Every run, in a topological order (each run after all its inputs);
  // runs of one stage are consecutive, in matrix order (the first foreach
  // variable varies slowest).
  std::vector<PlannedRun> runs;
  // Per stage name, the quantities `triax check` compares beyond the hash.
  std::map<std::string, std::vector<CheckedQuantity>> checks;
  // Where golden references live: <directory>/<golden_dir>/<name>.yaml;
  // the file's `golden:` key, default "../golden" (the repository's golden/).
  std::string golden_file;

  const PlannedRun& run(const std::string& id) const;  // std::out_of_range if none
};

// Reads and expands a pipeline file. Every error is a triax::InputError
// whose message starts with the location ("pipeline/smoke.yaml:12:5: ")
// and says what was expected: unknown key, wrong type, a reference to no
// stage or variable, an input match that selects no run, a cycle (naming
// the stages in it), a duplicate run id, a missing config file.
Plan load_plan(const std::string& path);

// The runs needed for the targets (stage names or run ids): the targets'
// runs and everything they read, transitively, in plan order. No targets:
// every run. InputError naming an unknown target.
std::vector<std::string> runs_for_targets(const Plan& plan, const std::vector<std::string>& targets);

// The DAG as Graphviz DOT (one node per run, labelled with its id and
// program; an edge from each input to its reader; runs of a stage in one
// cluster).
std::string plan_dot(const Plan& plan);

}  // namespace triax::pipeline
