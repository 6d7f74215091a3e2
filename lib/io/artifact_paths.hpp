#pragma once
// The files beside an artifact OUT, which the stages write and the
// pipeline runner looks for (a trailing ".h5" is dropped first, so shear.h5
// has shear.checkpoint.h5 and shear.run.yaml):
//   OUT.checkpoint.h5  the interrupted run's checkpoint (stage/checkpoint_file.hpp)
//   OUT.run.yaml       the run record: host, threads, seconds, rates (stage/stage_run.hpp)
#include <string>

namespace triax::io {

std::string checkpoint_path_for(const std::string& out_path);
std::string run_record_path_for(const std::string& out_path);

}  // namespace triax::io
