# lib/protocols: the laboratory procedure as loops over the engine's step.
add_library(triax_protocols
  consolidate_protocol.cpp
  isotropic_compression.cpp
  pack_protocol.cpp
  shear_protocol.cpp
  specimen.cpp
  target_void_ratio_pack.cpp
  throughput_benchmark.cpp
)
target_include_directories(triax_protocols PUBLIC ${CMAKE_SOURCE_DIR}/lib)
target_link_libraries(triax_protocols PUBLIC triax_core triax_dem triax_analysis)
