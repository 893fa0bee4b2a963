# Reliability suite (issue 5): the bad-input catalogue (bad_inputs/, bad_campaigns/) and fault
# injection (SIGKILL during runs and restart writes, corrupted restart files). About 30 s on 2 cores.
add_test(NAME ReliabilityCatalogue
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_catalogue.sh $<TARGET_FILE:slurry> $<TARGET_FILE:campaign> ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(ReliabilityCatalogue PROPERTIES LABELS reliability TIMEOUT 300)
# Disk full (a 400 kB tmpfs) and a file-size limit (ulimit -f) while a run writes: exit 4 with the
# reason, no half file under a final name, resumable, identical result. Needs root for the tmpfs.
add_test(NAME ReliabilityDiskFull COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/disk_full.sh $<TARGET_FILE:slurry>)
set_tests_properties(ReliabilityDiskFull PROPERTIES LABELS reliability TIMEOUT 120)
