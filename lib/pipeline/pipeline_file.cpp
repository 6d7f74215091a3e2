#include "pipeline/pipeline_file.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "pipeline/plan_expansion.hpp"
#include "pipeline/scalar_number.hpp"
#include "io/yaml_text.hpp"
#include "core/text.hpp"

namespace triax::pipeline {
namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kFileKeys = {"description", "vars", "config", "stages", "check", "golden"};
const std::vector<std::string> kStageKeys = {"description", "program", "foreach", "inputs", "config", "set", "sections",
                                             "resources"};
const std::vector<std::string> kResourceKeys = {"cpus", "memory", "time"};
const std::vector<std::string> kInputKeys = {"stage", "where"};
const std::vector<std::string> kToleranceKeys = {"absolute", "relative"};

// A variable: [A-Za-z_][A-Za-z0-9_]*; a stage may also have '-' after the
// first character (stage names become file names and DOT node names).
bool is_name(const std::string& text, bool dashes) {
  if (text.empty() || !(std::isalpha(static_cast<unsigned char>(text[0])) || text[0] == '_')) return false;
  for (const char c : text) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || (dashes && c == '-'))) return false;
  }
  return true;
}

void require_variable_name(const MapEntry& entry) {
  if (is_name(entry.key, false)) return;
  fail(entry.key_at,
       "'" + entry.key + "' is not a variable name, expected letters, digits and _, not starting with a digit");
}


// The keys of a list's elements: none when they are single values. A list
// of mappings (zipped foreach values) must have the same keys, variable
// names with single values, in every element; they come in the order its
// first element writes them. `what` names the list: "variable 'fines'".
std::vector<std::string> element_keys(const SourceNode& list, const SourceLocation& fallback, const std::string& what) {
  const std::string expected = "expected all single values or all mappings of the same variables to single values";
  std::vector<std::string> keys;
  bool maps = false;
  bool first = true;
  for (const auto& element : list.node) {
    const SourceNode value{element, list.file};
    const SourceLocation at = value.where(fallback);
    if (!element.IsScalar() && !element.IsMap()) {
      fail(at, "an element of " + what + " must be a single value or a mapping of variables to single values, not " +
                   io::yaml_text(element));
    }
    if (first) {
      maps = element.IsMap();
      first = false;
    } else if (element.IsMap() != maps) {
      fail(at, "an element of " + what + " is " + (maps ? "the single value " + io::yaml_text(element) : "a mapping") +
                   " but its first element is " + (maps ? "a mapping" : "a single value") + ", " + expected);
    }
    if (!maps) continue;
    std::vector<std::string> names;
    for (const auto& entry : map_entries(value, at, "an element of " + what)) {
      require_variable_name(entry);
      if (!entry.value.node.IsScalar()) {
        fail(entry.value_at(), "'" + entry.key + "' in an element of " + what + " must be a single value, not " +
                                   io::yaml_text(entry.value.node));
      }
      names.push_back(entry.key);
    }
    if (names.empty()) fail(at, "an element of " + what + " is an empty mapping, " + expected);
    if (keys.empty()) {
      keys = names;
      continue;
    }
    std::vector<std::string> sorted_names = names;
    std::vector<std::string> sorted_keys = keys;
    std::sort(sorted_names.begin(), sorted_names.end());
    std::sort(sorted_keys.begin(), sorted_keys.end());
    if (sorted_names != sorted_keys) {
      fail(at, "an element of " + what + " has the keys " + core::joined(names) +
                   ", expected the keys of its first element: " + core::joined(keys));
    }
  }
  return keys;
}

Variables read_vars(const MapEntry& section) {
  Variables vars;
  for (const auto& entry : map_entries(section.value, section.key_at, "vars")) {
    require_variable_name(entry);
    const YAML::Node& value = entry.value.node;
    if (value.IsSequence()) {
      element_keys(entry.value, entry.value_at(), "variable '" + entry.key + "'");
    } else if (!value.IsScalar()) {
      fail(entry.value_at(), "variable '" + entry.key + "' must be a value or a list of values, not " + io::yaml_text(value));
    }
    vars.emplace(entry.key, entry.value);
  }
  return vars;
}

// `config:` is a YAML file (relative to the pipeline file's directory) or an inline mapping.
SourceNode read_config(const MapEntry& entry, const std::string& directory) {
  SourceNode config = entry.value;
  if (config.node.IsScalar()) {
    const std::string path = (fs::path(directory) / config.node.Scalar()).lexically_normal().string();
    config = {load_yaml_file(path, entry.value_at()), path};
  }
  if (!config.node.IsNull() && !config.node.IsMap()) {
    fail(config.where(entry.value_at()),
         "the config must be a mapping of sections or the name of a YAML file, not " + io::yaml_text(config.node));
  }
  return config;
}

// Foreach values go into run ids, which are file names: "shear[f=0.2,p=100]".
void require_run_id_part(const std::string& variable, const std::string& value, const SourceLocation& at) {
  const bool safe = !value.empty() && std::all_of(value.begin(), value.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '+' || c == '-';
  });
  if (safe) return;
  fail(at, "the value '" + value + "' of foreach variable '" + variable +
               "' cannot be part of a run id (a file name), expected letters, digits and . _ + - only");
}

// A foreach variable's values: a list, or "${name}" naming a list variable;
// the list's elements are single values or mappings (zipped variables).
ForeachDecl read_foreach_variable(const MapEntry& entry, const Variables& vars) {
  require_variable_name(entry);
  const std::string expected = "a list of values such as [0.1, 0.2] or \"${name}\" naming a list variable";
  SourceNode list = entry.value;
  if (list.node.IsScalar()) {
    if (const auto name = variable_reference(list.node.Scalar())) {
      list = variable(*name, list.node.Scalar(), entry.value_at(), vars);
      if (!list.node.IsSequence()) {
        fail(entry.value_at(), "foreach variable '" + entry.key + "' must be " + expected + "; '" + *name +
                                   "' is the single value " + io::yaml_text(list.node));
      }
    }
  }
  if (!list.node.IsSequence()) {
    fail(entry.value_at(), "foreach variable '" + entry.key + "' must be " + expected + ", not " + io::yaml_text(list.node));
  }
  if (list.node.size() == 0) {
    fail(entry.value_at(), "foreach variable '" + entry.key + "' has no values, expected at least one");
  }
  const std::string what = "foreach variable '" + entry.key + "'";
  const std::vector<std::string> keys = element_keys(list, entry.value_at(), what);
  ForeachDecl decl{entry.key, entry.key_at, keys, {}, !keys.empty()};
  if (!decl.zipped) decl.variables = {entry.key};
  std::vector<SourceLocation> rows_at;
  for (const auto& element : list.node) {
    const SourceNode value{element, list.file};
    const SourceLocation at = value.where(entry.value_at());
    std::vector<SourceNode> row;
    for (const auto& variable : decl.variables) {
      const SourceNode part = decl.zipped ? SourceNode{element[variable], list.file} : value;
      require_run_id_part(variable, part.node.Scalar(), part.where(at));
      row.push_back(part);
    }
    for (std::size_t i = 0; i < decl.values.size(); ++i) {
      bool same = true;
      for (std::size_t k = 0; k < row.size(); ++k) {
        same = same && same_scalar(decl.values[i][k].node.Scalar(), row[k].node.Scalar());
      }
      if (!same) continue;
      if (!decl.zipped) {
        fail(at, what + " has the value " + element.Scalar() + " twice (first " + decl.values[i][0].node.Scalar() +
                     " at line " + std::to_string(rows_at[i].line) +
                     "), expected distinct values: each run id must be unique");
      }
      fail(at, what + " has the element " + io::yaml_text(element) + " twice (first at line " + std::to_string(rows_at[i].line) +
                   "), expected distinct elements: each run id must be unique");
    }
    decl.values.push_back(std::move(row));
    rows_at.push_back(at);
  }
  return decl;
}

// Each matrix variable comes from one foreach entry: zipped keys may not
// repeat another entry's variable.
void require_distinct_variables(const std::vector<ForeachDecl>& foreach) {
  for (std::size_t i = 0; i < foreach.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      for (const auto& variable : foreach[i].variables) {
        const auto& earlier = foreach[j].variables;
        if (std::find(earlier.begin(), earlier.end(), variable) == earlier.end()) continue;
        fail(foreach[i].where, "foreach variable '" + foreach[i].name + "' gives the matrix variable '" + variable +
                                   "', which foreach variable '" + foreach[j].name + "' (line " +
                                   std::to_string(foreach[j].where.line) +
                                   ") gives too, expected each matrix variable from one foreach entry");
      }
    }
  }
}

InputDecl read_input(const SourceNode& element, const SourceLocation& fallback) {
  InputDecl input;
  input.where = element.where(fallback);
  input.text = io::yaml_text(element.node);
  const std::string expected = "a stage name or {stage: NAME, where: {variable: value}}";
  if (element.node.IsScalar()) {
    input.stage = element.node.Scalar();
    input.stage_at = input.where;
    return input;
  }
  if (!element.node.IsMap()) fail(input.where, "an input must be " + expected + ", not " + input.text);
  const auto entries = map_entries(element, input.where, "an input");
  require_known_keys(entries, kInputKeys);
  for (const auto& entry : entries) {
    if (entry.key == "stage") {
      input.stage = scalar_text(entry.value, entry.key_at, "an input's stage", "a stage name");
      input.stage_at = entry.value_at();
    } else {
      input.conditions = map_entries(entry.value, entry.key_at, "an input's where");
      for (const auto& condition : input.conditions) require_variable_name(condition);
    }
  }
  if (input.stage.empty()) fail(input.where, "an input must name its stage, expected " + expected);
  return input;
}

std::vector<InputDecl> read_inputs(const MapEntry& entry) {
  const YAML::Node& list = entry.value.node;
  if (list.IsNull()) return {};
  if (!list.IsSequence()) {
    fail(entry.value_at(), "inputs must be a list of stage names or {stage: NAME, where: {...}}, not " + io::yaml_text(list));
  }
  std::vector<InputDecl> inputs;
  for (const auto& element : list) inputs.push_back(read_input({element, entry.value.file}, entry.value_at()));
  return inputs;
}

// `sections: [specimen, pack, ...]`: names of top-level config sections.
std::vector<std::string> read_sections(const MapEntry& entry) {
  const YAML::Node& list = entry.value.node;
  if (!list.IsSequence() || list.size() == 0)
    fail(entry.value_at(), "sections must be a non-empty list of config section names such as [shear, material], not " +
                               io::yaml_text(list));
  std::vector<std::string> sections;
  for (const auto& element : list) {
    const SourceNode item{element, entry.value.file};
    const std::string name = scalar_text(item, entry.value_at(), "a section name", "a config section such as shear");
    if (std::find(sections.begin(), sections.end(), name) != sections.end())
      fail(item.where(entry.value_at()), "section '" + name + "' is listed twice");
    sections.push_back(name);
  }
  return sections;
}

// `set:` keys are dotted paths into the configuration, as a program's --set.
std::vector<SetDecl> read_sets(const MapEntry& section) {
  std::vector<SetDecl> sets;
  for (const auto& entry : map_entries(section.value, section.key_at, "set")) {
    SetDecl set{{}, entry.key_at, entry.value};
    for (std::size_t start = 0;;) {
      const auto dot = entry.key.find('.', start);
      set.path.push_back(entry.key.substr(start, dot - start));
      if (set.path.back().empty()) {
        fail(entry.key_at, "set key '" + entry.key +
                               "' has an empty part, expected dotted names such as "
                               "shear.confining_pressure_kpa");
      }
      if (dot == std::string::npos) break;
      start = dot + 1;
    }
    sets.push_back(std::move(set));
  }
  return sets;
}

bool all_digits(const std::string& text) {
  return !text.empty() &&
         std::all_of(text.begin(), text.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); });
}

// SLURM's --time formats: MM, MM:SS, HH:MM:SS, D-HH, D-HH:MM, D-HH:MM:SS.
bool is_slurm_time(const std::string& text) {
  std::string clock = text;
  const auto dash = text.find('-');
  if (dash != std::string::npos) {
    if (!all_digits(text.substr(0, dash))) return false;
    clock = text.substr(dash + 1);
  }
  std::vector<std::string> parts;
  for (std::size_t start = 0;;) {
    const auto colon = clock.find(':', start);
    parts.push_back(clock.substr(start, colon - start));
    if (colon == std::string::npos) break;
    start = colon + 1;
  }
  if (parts.size() > 3) return false;
  for (const std::string& part : parts)
    if (!all_digits(part)) return false;
  for (std::size_t k = 1; k < parts.size(); ++k)
    if (std::stoi(parts[k]) >= 60) return false;  // minutes and seconds after the first part
  return true;
}

// 500M, 4G, 2048 (MB), 1T, 800K: what sbatch --mem takes.
bool is_slurm_memory(const std::string& text) {
  if (text.empty()) return false;
  const char unit = static_cast<char>(std::toupper(static_cast<unsigned char>(text.back())));
  const bool has_unit = unit == 'K' || unit == 'M' || unit == 'G' || unit == 'T';
  const std::string number = has_unit ? text.substr(0, text.size() - 1) : text;
  return all_digits(number) && number.find_first_not_of('0') != std::string::npos;
}

// resources: {cpus: 4, memory: "4G", time: "02:00:00"}
Resources read_resources(const MapEntry& section, const std::string& stage) {
  Resources resources;
  const std::string what = "the resources of stage '" + stage + "'";
  const auto entries = map_entries(section.value, section.key_at, what);
  require_known_keys(entries, kResourceKeys);
  for (const auto& entry : entries) {
    if (entry.key == "cpus") {
      const std::string text = scalar_text(entry.value, entry.key_at, "cpus of stage '" + stage + "'", "an integer >= 1");
      if (!all_digits(text) || text.size() > 6 || std::stoi(text) < 1)
        fail(entry.value_at(), "cpus of stage '" + stage + "' must be an integer >= 1, not " + io::yaml_text(entry.value.node));
      resources.cpus = std::stoi(text);
    } else if (entry.key == "memory") {
      const std::string text = scalar_text(entry.value, entry.key_at, "memory of stage '" + stage + "'",
                                           "a size such as 500M, 4G or 2048 (MB)");
      if (!is_slurm_memory(text))
        fail(entry.value_at(), "memory of stage '" + stage + "' must be a size such as 500M, 4G or 2048 (MB), not " +
                                   io::yaml_text(entry.value.node));
      resources.memory = text;
    } else {
      const std::string text = scalar_text(entry.value, entry.key_at, "time of stage '" + stage + "'",
                                           "a time limit such as 30, 02:00:00 or 1-12:00:00");
      if (!is_slurm_time(text))
        fail(entry.value_at(), "time of stage '" + stage +
                                   "' must be a SLURM time limit (MM, MM:SS, HH:MM:SS, D-HH, D-HH:MM or D-HH:MM:SS), "
                                   "not " + io::yaml_text(entry.value.node));
      resources.time = text;
    }
  }
  return resources;
}

StageDecl read_stage(const MapEntry& entry, const Variables& vars, const std::string& directory) {
  if (!is_name(entry.key, true)) {
    fail(entry.key_at, "'" + entry.key +
                           "' is not a stage name, expected letters, digits, _ and -, "
                           "starting with a letter or _");
  }
  StageDecl stage{entry.key, entry.key_at, {}, {}, {}, {YAML::Node(YAML::NodeType::Null), entry.value.file}, {}, {}, {}};
  const std::string what = "stage '" + entry.key + "'";
  if (!entry.value.node.IsMap()) {
    fail(entry.value_at(), what + " must be a mapping with a program, not " + io::yaml_text(entry.value.node));
  }
  const auto keys = map_entries(entry.value, entry.key_at, what);
  require_known_keys(keys, kStageKeys);
  for (const auto& key : keys) {
    if (key.key == "program") {
      stage.program =
          scalar_text(key.value, key.key_at, "the program of " + what, "an executable name such as triax-shear");
      if (stage.program.empty())
        fail(key.value_at(), "the program of " + what + " is empty, expected an executable name");
    } else if (key.key == "foreach") {
      for (const auto& variable : map_entries(key.value, key.key_at, "foreach")) {
        stage.foreach.push_back(read_foreach_variable(variable, vars));
      }
      require_distinct_variables(stage.foreach);
    } else if (key.key == "inputs") {
      stage.inputs = read_inputs(key);
    } else if (key.key == "config") {
      stage.config = read_config(key, directory);
    } else if (key.key == "set") {
      stage.sets = read_sets(key);
    } else if (key.key == "sections") {
      stage.sections = read_sections(key);
    } else if (key.key == "resources") {
      stage.resources = read_resources(key, entry.key);
    }
  }
  // A set into a section the stage does not get would vanish silently.
  if (!stage.sections.empty())
    for (const SetDecl& set : stage.sets)
      if (std::find(stage.sections.begin(), stage.sections.end(), set.path.front()) == stage.sections.end())
        fail(set.where, "set key in section '" + set.path.front() + "', which " + what +
                            " does not get: its sections are limited to the list under 'sections'");
  if (stage.program.empty()) fail(entry.key_at, what + " has no program, expected 'program: NAME' such as triax-shear");
  return stage;
}

std::string stage_names(const PipelineFile& file) {
  std::string names;
  for (const auto& stage : file.stages) names += (names.empty() ? "" : ", ") + stage.name;
  return names;
}

void require_stages_exist(const PipelineFile& file) {
  for (const auto& stage : file.stages) {
    for (const auto& input : stage.inputs) {
      if (file.stage(input.stage)) continue;
      fail(input.stage_at, "input '" + input.stage + "' of stage '" + stage.name +
                               "' names no stage, expected one of: " + stage_names(file));
    }
  }
}

double read_tolerance(const MapEntry& entry, const std::string& quantity) {
  const std::string what = "the " + entry.key + " tolerance of '" + quantity + "'";
  const auto value = decimal_number(scalar_text(entry.value, entry.key_at, what, "a number >= 0"));
  if (!value || *value < 0) fail(entry.value_at(), what + " must be a number >= 0, not " + io::yaml_text(entry.value.node));
  return *value;
}

// check: {stage: {quantity: {absolute: x, relative: y}}}
std::map<std::string, std::vector<CheckedQuantity>> read_checks(const MapEntry& section, const PipelineFile& file) {
  std::map<std::string, std::vector<CheckedQuantity>> checks;
  for (const auto& stage : map_entries(section.value, section.key_at, "check")) {
    if (!file.stage(stage.key)) {
      fail(stage.key_at, "check names no stage '" + stage.key + "', expected one of: " + stage_names(file));
    }
    auto& quantities = checks[stage.key];
    for (const auto& quantity : map_entries(stage.value, stage.key_at, "the checks of stage '" + stage.key + "'")) {
      CheckedQuantity checked{quantity.key, {}};
      const auto bounds = map_entries(quantity.value, quantity.key_at, "the tolerance of '" + quantity.key + "'");
      require_known_keys(bounds, kToleranceKeys);
      for (const auto& bound : bounds) {
        (bound.key == "absolute" ? checked.tolerance.absolute : checked.tolerance.relative) =
            read_tolerance(bound, quantity.key);
      }
      quantities.push_back(checked);
    }
  }
  return checks;
}

}  // namespace

const StageDecl* PipelineFile::stage(const std::string& name) const {
  for (const auto& decl : stages) {
    if (decl.name == name) return &decl;
  }
  return nullptr;
}

PipelineFile read_pipeline_file(const std::string& path) {
  const SourceLocation start{path, 1, 1};
  const SourceNode root{load_yaml_file(path, {path, 0, 0}), path};
  if (root.node.IsNull()) fail(start, "the pipeline file is empty, expected a mapping with stages");
  const auto sections = map_entries(root, start, "a pipeline file");
  require_known_keys(sections, kFileKeys);

  PipelineFile file;
  file.path = path;
  file.name = fs::path(path).stem().string();
  file.directory = fs::path(path).parent_path().string();
  if (file.directory.empty()) file.directory = ".";
  file.config = {YAML::Node(YAML::NodeType::Null), path};
  std::string golden = "../golden";
  // Sections may come in any order, but stages need vars, checks need stages.
  const auto section = [&sections](const std::string& key) -> const MapEntry* {
    for (const auto& entry : sections) {
      if (entry.key == key) return &entry;
    }
    return nullptr;
  };
  if (const auto* vars = section("vars")) file.vars = read_vars(*vars);
  if (const auto* config = section("config")) file.config = read_config(*config, file.directory);
  const auto* stages = section("stages");
  if (!stages) fail(start, "no 'stages:', expected a mapping of stage names to stages");
  for (const auto& entry : map_entries(stages->value, stages->key_at, "stages")) {
    file.stages.push_back(read_stage(entry, file.vars, file.directory));
  }
  if (file.stages.empty()) fail(stages->key_at, "'stages:' is empty, expected at least one stage");
  require_stages_exist(file);
  if (const auto* check = section("check")) file.checks = read_checks(*check, file);
  if (const auto* entry = section("golden")) {
    golden = scalar_text(entry->value, entry->key_at, "golden", "a directory name such as ../golden");
  }
  file.golden_file = (fs::path(file.directory) / golden / (file.name + ".yaml")).lexically_normal().string();
  return file;
}

Plan load_plan(const std::string& path) { return expand_plan(read_pipeline_file(path)); }

}  // namespace triax::pipeline
