# Campaign-manager tests: label "unit" (pure library, seconds) and "pipeline" (drive the campaign
# executable with tests/pipeline/fake_slurry.py, or the real slurry where it is built).
set(PIPE_FAKE_SLURRY ${CMAKE_CURRENT_SOURCE_DIR}/fake_slurry.py)
function(pipeline_test name label)
  add_executable(${name} ${name}.cpp pipe_test_util.cpp)
  target_link_libraries(${name} PRIVATE slurry_pipeline GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE FAKE_SLURRY="${PIPE_FAKE_SLURRY}"
    CAMPAIGN_EXE="$<TARGET_FILE:campaign>" PIPE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  if(TARGET slurry)
    target_compile_definitions(${name} PRIVATE REAL_SLURRY="$<TARGET_FILE:slurry>")
  endif()
  add_dependencies(${name} campaign)
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
endfunction()
foreach(t pipe_unit_expansion pipe_unit_identity pipe_unit_statistics pipe_unit_benchmarks pipe_unit_database
          pipe_unit_tables pipe_unit_benchmark_export pipe_unit_calibrate)
  pipeline_test(${t} unit)
endforeach()
# The end-to-end tests need python3 (standard library only) for the fake solver.
find_program(PIPE_PYTHON3 python3)
if(PIPE_PYTHON3)
  pipeline_test(pipe_integration pipeline)
  pipeline_test(pipe_views pipeline)
  if(TARGET slurry)
    add_dependencies(pipe_integration slurry)  # the real-solver test runs $<TARGET_FILE:slurry>
  endif()
else()
  message(WARNING "python3 not found: pipeline end-to-end tests (tests/pipeline/pipe_integration.cpp) not registered")
endif()
