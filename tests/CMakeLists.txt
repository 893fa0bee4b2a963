include(GoogleTest)
# Solver tests: one executable per file; label "unit" (fast) or "validation" (slow physics checks).
function(slurry_test name label)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE slurry_core GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE SLURRY_BIN="$<TARGET_FILE:slurry>")
  add_dependencies(${name} slurry)
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
endfunction()
file(GLOB SLURRY_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit_*.cpp)
foreach(f ${SLURRY_UNIT_TESTS})
  get_filename_component(n ${f} NAME_WE)
  slurry_test(${n} unit)
endforeach()
file(GLOB SLURRY_VALIDATION_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/validation_*.cpp)
foreach(f ${SLURRY_VALIDATION_TESTS})
  get_filename_component(n ${f} NAME_WE)
  slurry_test(${n} validation)
endforeach()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/pipeline/CMakeLists.txt)
  add_subdirectory(pipeline)
endif()

# `slurry bench --quick` produces well-formed JSON with the documented keys (the tank's too), core_scaling covering
# the lattice at every --sizes entry, both arithmetic probes and the cache-line transfer time (no
# timing is asserted). core_scaling may be null only where the test may use fewer than 2 CPUs (the
# bench needs one per thread); with 2, a failure to pin the threads fails the test.
add_test(NAME BenchSmoke COMMAND sh -c "$<TARGET_FILE:slurry> bench --json --quick --sizes 16 --repetitions 1 2>/dev/null | python3 -c \"import json,os,sys; d=json.load(sys.stdin); assert [r['threads'] for r in d]==[1,2]; [r[k] for r in d for k in ('roofline_mlups','stream19_update19_mlups','roofline_over_stream19','lattice_kernels','lattice_mlups','lattice_coupled_mlups','bytes_per_update','particle_updates_per_second','resolved','tank')]; assert all(r['resolved']['mlups']['median'] > 0 and r['resolved']['spheres'] > 1 for r in d); assert all(t['mlups']['median'] > 0 and t['seconds_per_revolution']['median'] > 0 and t['markers'] > 0 for r in d for t in r['tank']); c=d[1]['core_scaling']; assert c is not None or len(os.sched_getaffinity(0)) < 2, 'core_scaling is null on 2 CPUs'; assert c is None or ([l['cells_per_side'] for l in c['lattice']]==[16] and all(l[v]['speedup_over_mean_core']['median'] > 0 for l in c['lattice'] for v in ('single_phase','coupled')) and all(c['compute'][v]['speedup_over_mean_core']['median'] > 0 and len(c['compute'][v]['one_thread_per_core'])==2 for v in ('throughput_bound','latency_bound')) and c['cache_line_transfer_ns']['median'] > 0)\"")
# `slurry bench --lattice-only`: the probe, the yardsticks, the lattice sizes and the row kernels'
# A/B, and none of the particle, resolved or tank entries (what it leaves out costs no time). At 16^3
# (not the quick probe's 32^3) a probe of the lattice's own cells, and the fractions of it: with one
# repetition each is MLUPS x bytes per update / (probe x the probe's bytes per update), the bytes as
# the JSON states them; each of the three printed values has four significant digits (0.05%), so the
# ratio holds to 0.15%, checked to 0.2%.
add_test(NAME BenchLatticeOnly COMMAND sh -c "$<TARGET_FILE:slurry> bench --json --lattice-only --quick --sizes 16 --repetitions 1 --threads 1 2>/dev/null | python3 -c \"import json,sys; d=json.load(sys.stdin); assert [r['threads'] for r in d]==[1]; r=d[0]; [r[k] for k in ('roofline_mlups','stream19_update19_mlups','lattice_kernels','lattice_mlups','lattice_coupled_mlups')]; assert [l['cells_per_side'] for l in r['lattice']]==[16] and r['lattice'][0]['mlups']['median'] > 0; l=r['lattice'][0]; p=l['probe_mlups_same_cells']['median'] * r['roofline_bytes_per_update']; assert p > 0 and all(abs(l[f]['median'] - l[m]['median'] * r[b] / p) < 0.002 * l[f]['median'] for f, m, b in (('fraction_of_probe_same_cells', 'mlups', 'bytes_per_update'), ('coupled_fraction_of_probe_same_cells', 'coupled_mlups', 'bytes_per_update_coupled'))), l; assert not any(k in r for k in ('particles','base_case','resolved','tank','core_scaling')), sorted(r)\"")
set_tests_properties(BenchLatticeOnly PROPERTIES LABELS unit)
set_tests_properties(BenchSmoke PROPERTIES LABELS unit)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/slurm/CMakeLists.txt)  # label slurm: a real single-node Slurm (root)
  add_subdirectory(slurm)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/reliability/CMakeLists.txt)
  add_subdirectory(reliability)
endif()
add_subdirectory(fuzz)  # seed-corpus replay in every build; libFuzzer targets with SLURRY_FUZZ

# Every shipped campaign is accepted by the campaign manager and by the solver (slurry info per run).
add_test(NAME ShippedCampaignsAreValid COMMAND sh -c "d=$(mktemp -d) && cd $d && for f in ${CMAKE_SOURCE_DIR}/campaigns/*.yaml; do SLURRY_BIN=$<TARGET_FILE:slurry> $<TARGET_FILE:campaign> -q submit $f --dry-run > /dev/null || { echo \"refused: $f\"; exit 1; }; done; rm -rf $d")
set_tests_properties(ShippedCampaignsAreValid PROPERTIES LABELS pipeline)

# docs/spec.md is what scripts/gen_spec_doc.sh generates from schemas/run_spec.yaml (`slurry keys`).
add_test(NAME SpecDocIsCurrent COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/gen_spec_doc.sh $<TARGET_FILE:slurry> --check)
set_tests_properties(SpecDocIsCurrent PROPERTIES LABELS unit)
# Every command of the README's tutorial (```bash tutorial blocks) exits 0, on short campaigns.
add_test(NAME ReadmeTutorial COMMAND bash ${CMAKE_SOURCE_DIR}/tests/docs/readme_tutorial.sh ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR})
set_tests_properties(ReadmeTutorial PROPERTIES LABELS pipeline TIMEOUT 600)
# The quick campaign (the README's main job) ends with every run done; a few minutes on 2 cores.
add_test(NAME QuickCampaignEndsDone COMMAND bash ${CMAKE_SOURCE_DIR}/tests/pipeline/quick_campaign_done.sh
         ${CMAKE_SOURCE_DIR} $<TARGET_FILE:slurry> $<TARGET_FILE:campaign>)
set_tests_properties(QuickCampaignEndsDone PROPERTIES LABELS long TIMEOUT 1200)
target_link_libraries(unit_roofline PRIVATE slurry_bench)  # the bench's roofline probe
