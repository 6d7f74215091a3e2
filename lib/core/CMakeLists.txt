# lib/core: what every layer uses and no physics (ARCHITECTURE.md): for
# now the error type that bad input raises. Header-only; every library
# links it, and it links nothing of ours.
add_library(triax_core INTERFACE)
target_include_directories(triax_core INTERFACE ${CMAKE_SOURCE_DIR}/lib)
