#include "pipeline/stage_order.hpp"

#include <algorithm>

namespace triax::pipeline {
namespace {

std::size_t index_of(const PipelineFile& file, const std::string& stage) {
  return static_cast<std::size_t>(file.stage(stage) - file.stages.data());
}

// Every unplaced stage reads an unplaced stage (else it would have been
// placed), so walking "reads" from any of them must come back round.
[[noreturn]] void fail_cycle(const PipelineFile& file, const std::vector<bool>& placed) {
  const auto first = static_cast<std::size_t>(std::find(placed.begin(), placed.end(), false) - placed.begin());
  std::vector<std::size_t> walk{first};
  for (;;) {
    std::size_t next = 0;
    for (const auto& input : file.stages[walk.back()].inputs) {
      next = index_of(file, input.stage);
      if (!placed[next]) break;
    }
    const auto seen = std::find(walk.begin(), walk.end(), next);
    if (seen != walk.end()) {
      walk.erase(walk.begin(), seen);
      break;
    }
    walk.push_back(next);
  }
  // `walk` follows reads; data flows the other way. Start at the stage written first.
  std::reverse(walk.begin(), walk.end());
  std::rotate(walk.begin(), std::min_element(walk.begin(), walk.end()), walk.end());
  std::string cycle;
  for (const auto stage : walk) cycle += file.stages[stage].name + " -> ";
  cycle += file.stages[walk.front()].name;
  fail(file.stages[walk.front()].where,
       "the stages' inputs form a cycle: " + cycle + ", expected each stage to read only stages that do not read it");
}

}  // namespace

std::vector<std::size_t> stage_order(const PipelineFile& file) {
  const std::size_t count = file.stages.size();
  std::vector<bool> placed(count, false);
  std::vector<std::size_t> order;
  // Kahn's algorithm taking the first ready stage in file order each time.
  while (order.size() < count) {
    std::size_t ready = count;
    for (std::size_t i = 0; i < count && ready == count; ++i) {
      if (placed[i]) continue;
      const auto& inputs = file.stages[i].inputs;
      const bool inputs_placed = std::all_of(
          inputs.begin(), inputs.end(), [&](const InputDecl& input) { return placed[index_of(file, input.stage)]; });
      if (inputs_placed) ready = i;
    }
    if (ready == count) fail_cycle(file, placed);
    placed[ready] = true;
    order.push_back(ready);
  }
  return order;
}

}  // namespace triax::pipeline
