#include "pipeline/run_key.hpp"

#include "core/hash.hpp"

namespace triax::pipeline {

RunKey make_run_key(const std::string& program_hash, const std::string& config_yaml, std::vector<InputHash> inputs) {
  RunKey key{program_hash, core::text_hash(config_yaml), std::move(inputs), ""};
  // One line per component; ids are file names (no newline), hashes hex, and
  // the configuration enters through its hash: the text is unambiguous.
  std::string text = "triax run key 1\nprogram " + key.program_hash + "\nconfig " + key.config_hash + "\n";
  for (const InputHash& input : key.inputs) text += "input " + input.id + " " + input.output + "\n";
  key.key = core::text_hash(text);
  return key;
}

}  // namespace triax::pipeline
