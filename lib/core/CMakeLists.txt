# lib/core: what every layer uses and no physics (ARCHITECTURE.md): the
# error type of bad input, all hashing and starting programs. Every library links it; it
# links nothing of ours.
add_library(triax_core STATIC hash.cpp process.cpp run_program.cpp)
target_include_directories(triax_core PUBLIC ${CMAKE_SOURCE_DIR}/lib)
target_link_libraries(triax_core PRIVATE PkgConfig::XXHASH)
