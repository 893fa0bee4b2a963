# Fuzz targets (issue 5): the run-spec parser and the restart-file reader.
#   fuzz_spec.cpp     parse_run_spec on arbitrary text (with "#set k=v" lines as overrides)
#   fuzz_restart.cpp  H5Reader on arbitrary bytes (written to a temporary file)
# Seed corpora: corpus/spec/, corpus/restart/. scripts/fuzz.sh builds the libFuzzer binaries
# (SLURRY_FUZZ=ON, clang) and runs each for a bounded time. In every build, FuzzReplay.* replays
# the seed corpus through the same entry points (so the sanitizer build runs it under ASan/UBSan).
set(FUZZ_CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus)

foreach(t spec restart)
  if(NOT TARGET slurry_core)
    break()
  endif()
  add_executable(fuzz_${t}_replay fuzz_${t}.cpp replay_main.cpp)
  target_link_libraries(fuzz_${t}_replay PRIVATE slurry_core)
  add_test(NAME FuzzReplay.${t} COMMAND fuzz_${t}_replay ${FUZZ_CORPUS}/${t})
  set_tests_properties(FuzzReplay.${t} PROPERTIES LABELS "unit;reliability" TIMEOUT 120)
endforeach()

if(SLURRY_FUZZ)
  # Only the code under test is instrumented and linked: the parser and the reader do not depend
  # on the rest of slurry_core. yaml-cpp, fmt and HDF5 are the Debian (g++/libstdc++) builds,
  # which clang links against as it uses libstdc++ too.
  set(FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g -O1)
  add_executable(fuzz_spec fuzz_spec.cpp ${CMAKE_SOURCE_DIR}/solver/io/spec.cpp)
  target_link_libraries(fuzz_spec PRIVATE yaml-cpp fmt::fmt)
  add_executable(fuzz_restart fuzz_restart.cpp ${CMAKE_SOURCE_DIR}/solver/io/h5archive.cpp)
  target_link_libraries(fuzz_restart PRIVATE ${HDF5_C_LIBRARIES})
  target_include_directories(fuzz_restart SYSTEM PRIVATE ${HDF5_C_INCLUDE_DIRS})
  foreach(t fuzz_spec fuzz_restart)
    target_include_directories(${t} PRIVATE ${CMAKE_SOURCE_DIR}/solver ${CMAKE_BINARY_DIR}/generated)
    target_compile_options(${t} PRIVATE ${FUZZ_FLAGS})
    target_link_options(${t} PRIVATE ${FUZZ_FLAGS})
  endforeach()
endif()
