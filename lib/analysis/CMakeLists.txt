# lib/analysis: read-only measurements of engine states (rattlers, void
# ratios, coordination, sub-network stresses): what triax-micro reports.
add_library(triax_analysis
  rattlers.cpp
  state_analysis.cpp
  subnetworks.cpp
)
target_include_directories(triax_analysis PUBLIC ${CMAKE_SOURCE_DIR}/lib)
target_link_libraries(triax_analysis PUBLIC triax_core triax_dem)
