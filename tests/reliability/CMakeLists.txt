# Reliability suite (issue 5): the bad-input catalogue (bad_inputs/, bad_campaigns/) and fault
# injection (SIGKILL during runs and restart writes, corrupted restart files). About 30 s on 2 cores.
add_test(NAME ReliabilityCatalogue
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_catalogue.sh $<TARGET_FILE:slurry> $<TARGET_FILE:campaign> ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(ReliabilityCatalogue PROPERTIES LABELS reliability TIMEOUT 300)
