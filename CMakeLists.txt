cmake_minimum_required(VERSION 3.22)
project(slurry VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
# x86-64-v3 (AVX2): the lattice kernel is vectorised for it; this machine kind has it (/proc/cpuinfo).
# No FMA contraction: every result stays bit-identical to the x86-64-v2 build outside the lattice,
# and a scalar and a vectorised path of the same expression round the same way.
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -march=x86-64-v3 -ffp-contract=off -DNDEBUG")
option(SLURRY_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
if(SLURRY_SANITIZE)
  # -fno-sanitize-recover: a UBSan finding aborts the process, so it fails the test (scripts/sanitize.sh)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined)
endif()
# libFuzzer targets in tests/fuzz/ (clang only; scripts/fuzz.sh configures build-fuzz with it).
option(SLURRY_FUZZ "Build the libFuzzer targets in tests/fuzz (needs clang)" OFF)
if(SLURRY_FUZZ AND NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SLURRY_FUZZ needs clang (CMAKE_CXX_COMPILER=clang++-14), not ${CMAKE_CXX_COMPILER_ID}")
endif()
if(SLURRY_FUZZ)
  # A fuzz build holds only the fuzz targets: the parser and the reader need yaml-cpp, fmt, HDF5.
  find_package(HDF5 REQUIRED COMPONENTS C)
  find_package(yaml-cpp REQUIRED)
  find_package(fmt REQUIRED)
  file(READ ${CMAKE_SOURCE_DIR}/schemas/run_spec.yaml SLURRY_RUN_SCHEMA)
  configure_file(${CMAKE_SOURCE_DIR}/schemas/run_spec_schema.hpp.in
                 ${CMAKE_BINARY_DIR}/generated/run_spec_schema.hpp @ONLY)
  add_subdirectory(tests/fuzz)
  return()
endif()

find_package(OpenMP REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
find_package(fmt REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(GTest REQUIRED)

# The run-spec schema is compiled into both executables: one source of truth.
file(READ ${CMAKE_SOURCE_DIR}/schemas/run_spec.yaml SLURRY_RUN_SCHEMA)
configure_file(${CMAKE_SOURCE_DIR}/schemas/run_spec_schema.hpp.in
               ${CMAKE_BINARY_DIR}/generated/run_spec_schema.hpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/schemas/run_spec.yaml)

add_subdirectory(solver)
add_subdirectory(bench)
if(EXISTS ${CMAKE_SOURCE_DIR}/pipeline/CMakeLists.txt)
  add_subdirectory(pipeline)
endif()

enable_testing()
add_subdirectory(tests)
