# lib/fit: the failure-criterion fits of triax-fit (Eqs. 9 and 10, Ceres).
# Ceres is a static library of about 4 MB: only this library links it.
add_library(triax_fit
  failure_criteria.cpp
  fines_groups.cpp
  fit_artifact.cpp
  fit_text.cpp
  least_squares.cpp
  peaks.cpp
  starting_values.cpp
)
target_include_directories(triax_fit PUBLIC ${CMAKE_SOURCE_DIR}/lib)
target_link_libraries(triax_fit PUBLIC triax_core triax_io_files PRIVATE Ceres::ceres Eigen3::Eigen)
