#include "pipeline/plan_expansion.hpp"

#include <set>
#include <utility>

#include "pipeline/canonical_yaml.hpp"
#include "pipeline/config_overlay.hpp"
#include "pipeline/scalar_number.hpp"
#include "pipeline/stage_order.hpp"
#include "pipeline/substitution.hpp"
#include "io/yaml_text.hpp"

namespace triax::pipeline {
namespace {

// One point of a stage's matrix: (variable, value) in foreach order.
using MatrixPoint = std::vector<std::pair<std::string, SourceNode>>;

// The Cartesian product of the foreach entries, the first varying slowest;
// within a point, each entry's variables in their order.
std::vector<MatrixPoint> matrix_points(const StageDecl& stage) {
  std::vector<MatrixPoint> points{{}};
  for (const auto& variable : stage.foreach) {
    std::vector<MatrixPoint> longer;
    for (const auto& point : points) {
      for (const auto& row : variable.values) {
        longer.push_back(point);
        // Zipped variables vary together: one row is all of them.
        for (std::size_t i = 0; i < row.size(); ++i) longer.back().emplace_back(variable.variables[i], row[i]);
      }
    }
    points = std::move(longer);
  }
  return points;
}

std::string run_id(const StageDecl& stage, const MatrixPoint& point) {
  if (point.empty()) return stage.name;
  std::string id = stage.name + "[";
  for (std::size_t i = 0; i < point.size(); ++i) {
    id += (i == 0 ? "" : ",") + point[i].first + "=" + point[i].second.node.Scalar();
  }
  return id + "]";
}

// The file's base config, the stage's over it, then its `set:` entries.
std::string run_config(const PipelineFile& file, const StageDecl& stage, const Variables& variables) {
  // reset(), not =: Node's operator= would write into the tree it names.
  YAML::Node config = substitute(file.config, variables);
  if (!stage.config.node.IsNull()) config.reset(merged(config, substitute(stage.config, variables)));
  for (const auto& set : stage.sets) config.reset(with_value_at(config, set.path, substitute(set.value, variables)));
  if (!stage.sections.empty() && config.IsMap()) {
    YAML::Node kept(YAML::NodeType::Map);
    for (const auto& section : stage.sections)
      if (config[section]) kept[section] = config[section];
    config.reset(kept);
  }
  return canonical_yaml(config);
}

std::string foreach_names(const StageDecl& stage) {
  std::string names;
  for (const auto& entry : stage.foreach) {
    for (const auto& variable : entry.variables) names += (names.empty() ? "" : ", ") + variable;
  }
  return names;
}

bool has_variable(const StageDecl& stage, const std::string& name) {
  for (const auto& entry : stage.foreach) {
    for (const auto& variable : entry.variables) {
      if (variable == name) return true;
    }
  }
  return false;
}

// What a run of `source` must have for `input` of `reader` to select it.
std::map<std::string, std::string> required_matrix(const InputDecl& input, const StageDecl& source,
                                                   const PlannedRun& reader, const Variables& variables) {
  std::map<std::string, std::string> required;
  for (const auto& condition : input.conditions) {
    if (!has_variable(source, condition.key)) {
      const std::string names = foreach_names(source);
      fail(condition.key_at, "stage '" + source.name + "' has no foreach variable '" + condition.key + "', expected " +
                                 (names.empty() ? "no where: it has no foreach" : "one of: " + names));
    }
    const YAML::Node value = substitute(condition.value, variables);
    if (!value.IsScalar()) {
      fail(condition.value_at(), "where " + condition.key + " must be a single value, not " + io::yaml_text(value));
    }
    required[condition.key] = value.Scalar();
  }
  for (const auto& [name, value] : reader.matrix) {
    if (has_variable(source, name)) required.emplace(name, value);  // where: wins
  }
  return required;
}

std::string describe(const std::map<std::string, std::string>& matrix) {
  std::string text;
  for (const auto& [name, value] : matrix) text += (text.empty() ? "" : ", ") + name + "=" + value;
  return text;
}

std::vector<std::string> selected_inputs(const InputDecl& input, const StageDecl& source,
                                         const std::vector<const PlannedRun*>& candidates, const PlannedRun& reader,
                                         const Variables& variables) {
  const auto required = required_matrix(input, source, reader, variables);
  std::vector<std::string> ids;
  for (const PlannedRun* candidate : candidates) {
    bool agrees = true;
    for (const auto& [name, value] : required) agrees = agrees && same_scalar(candidate->matrix.at(name), value);
    if (agrees) ids.push_back(candidate->id);
  }
  if (ids.empty()) {
    fail(input.where, "input " + input.text + " of run '" + reader.id + "' selects no run of stage '" + source.name +
                          "', expected a run with " + describe(required));
  }
  return ids;
}

}  // namespace

Plan expand_plan(const PipelineFile& file) {
  Plan plan;
  plan.file = file.path;
  plan.name = file.name;
  plan.directory = file.directory;
  plan.checks = file.checks;
  plan.golden_file = file.golden_file;
  // A stage's runs, by stage name, once they are planned (inputs come first).
  std::map<std::string, std::vector<std::size_t>> runs_of;
  std::set<std::string> ids;
  for (const std::size_t index : stage_order(file)) {
    const StageDecl& stage = file.stages[index];
    for (const auto& point : matrix_points(stage)) {
      PlannedRun run;
      run.id = run_id(stage, point);
      run.stage = stage.name;
      run.program = stage.program;
      run.where = stage.where;
      run.resources = stage.resources;
      Variables variables = file.vars;
      for (const auto& [name, value] : point) {
        run.matrix[name] = value.node.Scalar();
        variables.insert_or_assign(name, value);  // foreach shadows vars
      }
      // Distinct foreach values make distinct ids; this guards the rule.
      if (!ids.insert(run.id).second) fail(stage.where, "duplicate run id '" + run.id + "', expected unique ids");
      run.config_yaml = run_config(file, stage, variables);
      for (const auto& input : stage.inputs) {
        std::vector<const PlannedRun*> candidates;
        for (const std::size_t i : runs_of[input.stage]) candidates.push_back(&plan.runs[i]);
        const auto selected = selected_inputs(input, *file.stage(input.stage), candidates, run, variables);
        run.inputs.insert(run.inputs.end(), selected.begin(), selected.end());
      }
      runs_of[stage.name].push_back(plan.runs.size());
      plan.runs.push_back(std::move(run));
    }
  }
  return plan;
}

}  // namespace triax::pipeline
