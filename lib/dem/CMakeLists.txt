# lib/dem: the engine. Knows nothing of files.
add_library(triax_dem
  contact_list.cpp
  material.cpp
  measurements.cpp
  neighbour_search.cpp
  system.cpp
)
target_include_directories(triax_dem PUBLIC ${CMAKE_SOURCE_DIR}/lib)
target_link_libraries(triax_dem PUBLIC triax_core Eigen3::Eigen OpenMP::OpenMP_CXX)
