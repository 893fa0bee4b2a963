# Reliability suite (issue 5), label "reliability". Each part writes one line to summary/<part>.txt;
# ReliabilitySummary (run after all of them, as the cleanup of the fixture that ReliabilitySummaryReset
# sets up) prints one table: bad inputs tried, faults injected, runs lost, results changed.
set(REL_SUMMARY ${CMAKE_CURRENT_BINARY_DIR}/summary)
add_test(NAME ReliabilitySummaryReset COMMAND sh -c "rm -rf '${REL_SUMMARY}' && mkdir -p '${REL_SUMMARY}'")
set_tests_properties(ReliabilitySummaryReset PROPERTIES LABELS reliability FIXTURES_SETUP reliability_summary)

# The bad-input catalogue (bad_inputs/, bad_campaigns/) and fault injection (SIGKILL during runs and
# restart writes, corrupted restart files). About 30 s on 2 cores.
add_test(NAME ReliabilityCatalogue
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_catalogue.sh $<TARGET_FILE:slurry> $<TARGET_FILE:campaign>
                 ${CMAKE_CURRENT_SOURCE_DIR} ${REL_SUMMARY}/catalogue.txt)
set_tests_properties(ReliabilityCatalogue PROPERTIES LABELS reliability TIMEOUT 300 FIXTURES_REQUIRED reliability_summary)
# Disk full (a 400 kB tmpfs) and a file-size limit (ulimit -f) while a run writes: exit 4 with the
# reason, no half file under a final name, resumable, identical result. Needs root for the tmpfs.
add_test(NAME ReliabilityDiskFull COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/disk_full.sh $<TARGET_FILE:slurry>
                                          ${REL_SUMMARY}/disk_full.txt)
set_tests_properties(ReliabilityDiskFull PROPERTIES LABELS reliability TIMEOUT 120 FIXTURES_REQUIRED reliability_summary)
# Through the campaign manager, with the real solver: two managers plus a reader on one database,
# disk full (tmpfs) and ulimit -f under the manager, a diverging run and retry. About 30 s.
add_test(NAME ReliabilityCampaignFaults
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/campaign_faults.sh $<TARGET_FILE:campaign> $<TARGET_FILE:slurry>
                 ${REL_SUMMARY}/campaign_faults.txt)
set_tests_properties(ReliabilityCampaignFaults PROPERTIES LABELS reliability TIMEOUT 400 FIXTURES_REQUIRED reliability_summary)

add_test(NAME ReliabilitySummary
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/summary.sh ${REL_SUMMARY} catalogue disk_full campaign_faults)
set_tests_properties(ReliabilitySummary PROPERTIES LABELS reliability FIXTURES_CLEANUP reliability_summary
                     DEPENDS "ReliabilityCatalogue;ReliabilityDiskFull;ReliabilityCampaignFaults")
