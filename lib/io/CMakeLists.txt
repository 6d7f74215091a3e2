# lib/io: files. Configuration (YAML + --set), HDF5 artifacts and the
# specimen state in them, XDMF for ParaView, sphere CSV, content hashes.
add_library(triax_io
  artifact_file.cpp
  artifact_paths.cpp
  artifact_values.cpp
  config.cpp
  content_hash.cpp
  data_hash.cpp
  engine_config.cpp
  hdf5.cpp
  sphere_csv.cpp
  state_file.cpp
  text_file.cpp
  xdmf.cpp
)
target_include_directories(triax_io PUBLIC ${CMAKE_SOURCE_DIR}/lib)
# Only the HDF5 C API is used (DEPENDENCIES.md: the 1.10 C++ API cannot turn
# off time tracking on groups). PUBLIC because io/hdf5.hpp includes <hdf5.h>
# for the tests and for stages that add their own datasets.
target_link_libraries(triax_io PUBLIC triax_core triax_dem yaml-cpp hdf5::hdf5 PRIVATE PkgConfig::XXHASH)
