file(GLOB_RECURSE SLURRY_CORE_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/lattice/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/particles/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/coupling/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/scenes/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cpp)
add_library(slurry_core STATIC ${SLURRY_CORE_SOURCES})
# The row kernels' sqrt (the Smagorinsky rates) as one vector instruction: without errno the
# compiler needs no branch to the library call, so the loop vectorises. Results are unchanged (IEEE
# sqrt either way); only errno is not set. And no contraction into fused multiply-adds in any build
# type (Release sets it for everything): the two builds' same bytes rest on the fmas being the ones
# the source writes (lattice_rows.inc).
set_source_files_properties(lattice/lattice.cpp lattice/lattice_avx512.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-ffp-contract=off")
target_include_directories(slurry_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated)
target_compile_definitions(slurry_core PUBLIC SLURRY_VERSION="${PROJECT_VERSION}")
target_link_libraries(slurry_core PUBLIC OpenMP::OpenMP_CXX Eigen3::Eigen yaml-cpp spdlog::spdlog fmt::fmt
                      ${HDF5_C_LIBRARIES})
target_include_directories(slurry_core SYSTEM PUBLIC ${HDF5_C_INCLUDE_DIRS})

add_executable(slurry main.cpp)
target_link_libraries(slurry PRIVATE slurry_core slurry_bench CLI11::CLI11)
