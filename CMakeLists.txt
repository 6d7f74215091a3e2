cmake_minimum_required(VERSION 3.25)
project(triax VERSION 0.1.0 LANGUAGES C CXX)

# One build for the whole product: libraries in lib/, thin mains in stages/,
# tests in tests/. Every dependency comes from Debian 12 packages.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(TRIAX_WERROR "Treat warnings as errors (CI turns this on)" OFF)
option(TRIAX_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)

# Determinism: no contraction of a*b+c into FMA, no fast-math, ever. The same
# inputs must give the same bits on every machine and thread count.
add_compile_options(-ffp-contract=off -fno-fast-math -Wall -Wextra -Wpedantic)
if(TRIAX_WERROR)
  add_compile_options(-Werror)
endif()
if(TRIAX_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(HDF5 REQUIRED COMPONENTS C CXX)
find_package(Ceres REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenMP REQUIRED)
find_package(GTest REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(XXHASH REQUIRED IMPORTED_TARGET libxxhash)

# The version every artifact carries in its provenance.
execute_process(COMMAND git describe --always --dirty --tags
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
  OUTPUT_VARIABLE TRIAX_GIT_DESCRIBE OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT TRIAX_GIT_DESCRIBE)
  set(TRIAX_GIT_DESCRIBE "unknown")
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

add_subdirectory(lib)
add_subdirectory(stages)
add_subdirectory(pipeline)

# `cmake --install` puts every program in one bin/, where triax finds the
# stages beside itself.
install(TARGETS triax triax-pack triax-consolidate triax-shear triax-micro triax-fit triax-report triax-bench
        RUNTIME DESTINATION bin)

enable_testing()
add_subdirectory(tests)
