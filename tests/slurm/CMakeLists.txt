# Slurm suite (issue 6): starts a real single-node Slurm on this machine (root; installs Debian's
# slurm-wlm and munge with apt when missing), runs campaigns through it and stops it. Label "slurm";
# scripts/test.sh leaves it out (-LE slurm) and .ci/run runs it on its own. Fails where Slurm cannot start.
add_test(NAME SlurmSuite
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_suite.sh $<TARGET_FILE:slurry> $<TARGET_FILE:campaign> ${CMAKE_SOURCE_DIR})
set_tests_properties(SlurmSuite PROPERTIES LABELS slurm TIMEOUT 900 RUN_SERIAL TRUE)

# Parsing of scontrol/jobcomp records, Slurm times and the executor flags: no Slurm needed (label unit).
add_executable(slurm_unit_parsing slurm_unit_parsing.cpp)
target_link_libraries(slurm_unit_parsing PRIVATE slurry_pipeline GTest::gtest_main)
gtest_discover_tests(slurm_unit_parsing PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
