# triax: the pipeline runner. Its main only parses options (lib/pipeline).
add_executable(triax main.cpp)
target_link_libraries(triax PRIVATE triax_pipeline CLI11::CLI11)
