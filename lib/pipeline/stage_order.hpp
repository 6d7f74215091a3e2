#pragma once
// The order in which a plan lists its stages: each after every stage it
// reads, and otherwise in file order.
#include <cstddef>
#include <vector>

#include "pipeline/pipeline_file.hpp"

namespace triax::pipeline {

// Indices into file.stages. Inputs must name existing stages. A cycle is
// an InputError at its first stage in file order naming the stages in it,
// in the direction data flows: "the stages' inputs form a cycle: a -> b -> a".
std::vector<std::size_t> stage_order(const PipelineFile& file);

}  // namespace triax::pipeline
