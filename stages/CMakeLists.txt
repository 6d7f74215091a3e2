# One folder per executable; each main only parses options and calls lib/.
add_executable(triax-bench bench/main.cpp)
target_include_directories(triax-bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(triax-bench PRIVATE triax_protocols triax_io triax_stage CLI11::CLI11)

foreach(stage pack consolidate shear micro fit report)
  add_executable(triax-${stage} ${stage}/main.cpp)
  target_include_directories(triax-${stage} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(triax-${stage} PRIVATE triax_stage CLI11::CLI11)
endforeach()
