# lib/io: files. Configuration (YAML + --set), HDF5 artifacts and the
# specimen state in them, XDMF for ParaView, sphere CSV, content hashes.
# Two libraries, so that what knows no physics links none:
#   triax_io_files  artifacts, provenance, tables, attributes, config, text
#                   files, data hashes, XDMF; core only (the runner, fit and
#                   report link this)
#   triax_io        the engine's things in files: the specimen state, its
#                   hash, sphere CSV, the engine's config keys; links dem
add_library(triax_io_files
  artifact_file.cpp
  artifact_paths.cpp
  artifact_values.cpp
  config.cpp
  data_hash.cpp
  hdf5.cpp
  text_file.cpp
  xdmf.cpp
)
target_include_directories(triax_io_files PUBLIC ${CMAKE_SOURCE_DIR}/lib)
# Only the HDF5 C API is used (DEPENDENCIES.md: the 1.10 C++ API cannot turn
# off time tracking on groups). PUBLIC because io/hdf5.hpp includes <hdf5.h>
# for the tests and for stages that add their own datasets.
target_link_libraries(triax_io_files PUBLIC triax_core yaml-cpp hdf5::hdf5)

add_library(triax_io
  content_hash.cpp
  engine_config.cpp
  sphere_csv.cpp
  state_file.cpp
)
target_include_directories(triax_io PUBLIC ${CMAKE_SOURCE_DIR}/lib)
target_link_libraries(triax_io PUBLIC triax_io_files triax_dem)
