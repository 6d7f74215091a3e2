# lib/dem: the engine. Knows nothing of files.
add_library(triax_dem
  contact_batch.cpp
  contact_list.cpp
  material.cpp
  measurements.cpp
  particles.cpp
  integration.cpp
  space_order.cpp
  touch_filter.cpp
  neighbour_search.cpp
  share_plan.cpp
  system.cpp
)
target_include_directories(triax_dem PUBLIC ${CMAKE_SOURCE_DIR}/lib)
target_link_libraries(triax_dem PUBLIC triax_core Eigen3::Eigen OpenMP::OpenMP_CXX)
# The batched contact law is vectorised: a vector sqrt cannot set errno,
# and the law's selections (rescale or not, slide or stick) become vector
# blends only where the arithmetic may run on lanes that discard it
# (no FP traps). Neither changes a result, unlike -ffast-math: the values
# are IEEE's either way, only errno and the exception flags are not kept
# (test ContactBatch checks the bits against the scalar law).
set_source_files_properties(contact_batch.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math")
