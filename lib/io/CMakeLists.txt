# lib/io: configuration (YAML + --set), HDF5 artifacts, sphere CSV, hashes,
# and the conventions every program's main shares.
add_library(triax_io
  artifact_values.cpp
  checkpoint_file.cpp
  config.cpp
  content_hash.cpp
  data_hash.cpp
  engine_config.cpp
  hdf5.cpp
  program.cpp
  progress.cpp
  run_loop.cpp
  sphere_csv.cpp
  stage_run.cpp
  state_file.cpp
  stop_signal.cpp
  text_file.cpp
  xdmf.cpp
)
target_include_directories(triax_io PUBLIC ${CMAKE_SOURCE_DIR}/lib)
# Only the HDF5 C API is used (DEPENDENCIES.md: the 1.10 C++ API cannot turn
# off time tracking on groups). PUBLIC because io/hdf5.hpp includes <hdf5.h>
# for the tests and for stages that add their own datasets.
target_link_libraries(triax_io PUBLIC triax_core triax_dem triax_protocols yaml-cpp hdf5::hdf5 OpenMP::OpenMP_CXX PRIVATE PkgConfig::XXHASH)
# The version every artifact's provenance carries (stage_run.cpp only).
target_compile_definitions(triax_io PRIVATE TRIAX_VERSION="${TRIAX_GIT_DESCRIBE}")
