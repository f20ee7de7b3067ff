# STP arena: a deterministic RoboCup Small-Size (2004) simulation and tournament harness.
# Three parts and one wall (DESIGN.md section 1): stp links sim_wire, never sim.
cmake_minimum_required(VERSION 3.25)
project(stp_arena VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(STP_ARENA_TESTS "Build the GoogleTest suites" ON)
option(STP_ARENA_BENCHMARKS "Build the Google Benchmark programs" ON)
option(STP_ARENA_FUZZ "Build the libFuzzer targets of fuzz/ (scripts/fuzz; needs clang)" OFF)
set(STP_ARENA_SANITIZE "" CACHE STRING
    "Sanitizers for every target: address,undefined or thread (scripts/test --sanitize)")

# Determinism (DESIGN.md section 4): no fast-math flags, no contraction of a*b+c into FMAs that
# would make results depend on the instruction selection.
add_compile_options(-Wall -Wextra -Wpedantic -ffp-contract=off)

# A sanitizer build (scripts/test --sanitize, scripts/fuzz): every report ends the program, so a
# test sees it as a failure instead of a line in a log nobody reads. It is compiled -O1 with line
# tables only, whatever the build type: a report needs no more than file and line, and it costs
# less than -O2 -g: 12 % less compile CPU over five of the project's files, 4 to 20 % each (the
# front end, not the optimiser, dominates a sanitized compile), and objects 40 to 57 % smaller.
if(STP_ARENA_SANITIZE)
  add_compile_options(-fsanitize=${STP_ARENA_SANITIZE} -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${STP_ARENA_SANITIZE})
  foreach(type RELEASE RELWITHDEBINFO DEBUG MINSIZEREL)
    set(CMAKE_CXX_FLAGS_${type} "-O1 -gline-tables-only -DNDEBUG")
  endforeach()
endif()
# The fuzz targets need the libraries' edges counted (libFuzzer's coverage); the same build serves
# the sanitized test suite, whose programs link the coverage hooks' default no-op versions.
if(STP_ARENA_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(box2d REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
find_package(ZLIB REQUIRED)
find_package(Protobuf REQUIRED)  # the SSL formats (arena/ssl)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)  # compressed match logs (arena/log)
find_package(Python3 REQUIRED COMPONENTS Interpreter)  # scripts/check-layers, scripts/house-digests

# Include roots that expose one folder each (sim/wire alone, one per stp layer): symbolic links
# into the source tree, made by sim/ and stp/ at configure time.
set(STP_INCLUDE_ROOTS ${PROJECT_BINARY_DIR}/include_roots)

add_subdirectory(sim)
add_subdirectory(stp)
add_subdirectory(arena arena_lib)  # build/arena is the executable
if(STP_ARENA_FUZZ)
  add_subdirectory(fuzz)
endif()

if(STP_ARENA_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
