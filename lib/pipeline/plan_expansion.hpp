#pragma once
// A read pipeline file turned into concrete runs: each stage's foreach
// matrix, each run's configuration and the runs its inputs select.
#include "pipeline/pipeline_file.hpp"
#include "pipeline/plan.hpp"

namespace triax::pipeline {

// Input selection: an input entry of run R selects the runs of its stage
// whose matrix agrees with R's on every variable both have, except that a
// variable given in the entry's `where:` must equal that value instead
// (so `where: {p: 100}` reads p=100 whatever R's own p). Values compare
// by same_scalar (100 == 100.0). Selected runs come in their stage's matrix
// order; an entry that selects nothing for some run is an InputError.
Plan expand_plan(const PipelineFile& file);

}  // namespace triax::pipeline
