find_package(GTest REQUIRED)

# CTest runs two tests at a time on two cores: each test is given one OpenMP thread, since
# oversubscribed OpenMP barriers stall for whole time slices.

# Unit tests: operators, neighbours, scene errors, free surface, restart.
add_executable(unit_tests
  test_weight_function.cpp
  test_equation_of_state.cpp
  test_operators.cpp
  test_neighbour_search.cpp
  test_verlet_lists.cpp
  test_free_surface.cpp
  test_scene_errors.cpp
  test_restart.cpp
  test_fluid_fraction.cpp
  test_health.cpp
  test_sps.cpp
  test_hydraulics.cpp
  test_compare.cpp
  test_mls.cpp
  test_pressure_poisson.cpp
  test_outflow.cpp
  test_collision.cpp
  test_lattice.cpp
  test_model_registry.cpp
  test_viscous_hold.cpp
  test_shifting.cpp
)
target_link_libraries(unit_tests PRIVATE mps compare_lib GTest::gtest GTest::gtest_main)
target_compile_definitions(unit_tests PRIVATE WEIRLAB_TEST_TMP="${CMAKE_BINARY_DIR}/test_tmp")
include(GoogleTest)
gtest_discover_tests(unit_tests DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT OMP_NUM_THREADS=1)

# Validation against analytic solutions and experiments (whole runs, a minute or two each).
add_executable(validation_tests
  test_hydrostatic.cpp
  test_dam_break.cpp
  test_open_channel.cpp
  test_semi_implicit.cpp
)
target_link_libraries(validation_tests PRIVATE mps GTest::gtest GTest::gtest_main)
target_compile_definitions(validation_tests PRIVATE WEIRLAB_TEST_TMP="${CMAKE_BINARY_DIR}/test_tmp")
add_test(NAME validation COMMAND validation_tests)
set_tests_properties(validation PROPERTIES TIMEOUT 2400 LABELS validation ENVIRONMENT OMP_NUM_THREADS=1)

# The command line: errors, exit codes, outputs, restart.
add_test(NAME cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:mps_cli> ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/test_tmp/cli)
set_tests_properties(cli PROPERTIES TIMEOUT 600 ENVIRONMENT OMP_NUM_THREADS=1)

# The compare command line on a coarse particle run: errors, outputs, report.
add_test(NAME compare_cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/compare_cli_test.sh $<TARGET_FILE:mps_cli> $<TARGET_FILE:compare_cli>
         ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/test_tmp/compare_cli)
set_tests_properties(compare_cli PROPERTIES TIMEOUT 600 ENVIRONMENT OMP_NUM_THREADS=1)

# scripts/campaign: plan, resume, divergence reported, report, bad campaign files.
add_test(NAME campaign COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/campaign_test.sh ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/test_tmp/campaign)
set_tests_properties(campaign PROPERTIES TIMEOUT 300 ENVIRONMENT OMP_NUM_THREADS=1)

# Three rows of the stability campaign: a forced time step caught, semi-implicit still water, the coarsest weir.
add_test(NAME stability COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/stability_test.sh ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/test_tmp/stability)
set_tests_properties(stability PROPERTIES TIMEOUT 900 ENVIRONMENT OMP_NUM_THREADS=1)

# The coarse weir campaign: both methods, two resolutions each, compared with the truth run.
add_test(NAME campaign_weir COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/campaign_weir_test.sh ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/test_tmp/campaign_weir)
set_tests_properties(campaign_weir PROPERTIES TIMEOUT 1200 LABELS foam ENVIRONMENT OMP_NUM_THREADS=1)

# The rating curve: the relation against the ideal weir and the measured point, the report's verdicts;
# three discharges by both methods against the relation.
add_test(NAME rating_curve COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_rating_curve.py ${CMAKE_SOURCE_DIR})
add_test(NAME campaign_rating COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/campaign_rating_test.sh ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/test_tmp/campaign_rating)
set_tests_properties(campaign_rating PROPERTIES TIMEOUT 1800 LABELS foam ENVIRONMENT OMP_NUM_THREADS=1)

# The VOF side's water surface (foam_cases/collect.py) on a synthetic step in fluid fraction.
add_test(NAME collect_surface COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_collect.py ${CMAKE_SOURCE_DIR})
add_test(NAME record_wall_to_steady COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_record.py ${CMAKE_SOURCE_DIR})
add_test(NAME modular_limit_crossing COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_modular_limit.py ${CMAKE_SOURCE_DIR})
add_test(NAME equal_error_costs COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_equal_error.py ${CMAKE_SOURCE_DIR})
# The scripts' shared package (scripts/weirlab): the atomic write cut off mid-write, the readers, foam_run's steps.
add_test(NAME weirlab_package COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_weirlab.py ${CMAKE_SOURCE_DIR} $<TARGET_FILE:mps_cli>)
# Every Python tool and foam_run answer --help with exit code 0; a malformed command line is an error line.
add_test(NAME tools_help COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/help_test.sh ${CMAKE_SOURCE_DIR})
# The still tank follows the water its start lattice holds (scripts/still_water.py, a lowered block).
add_test(NAME still_water_level COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_still_water.py ${CMAKE_SOURCE_DIR} $<TARGET_FILE:mps_cli>)
set_tests_properties(still_water_level PROPERTIES TIMEOUT 300 ENVIRONMENT OMP_NUM_THREADS=1)

# The VOF reference: meshes of every shipped scene, a coarse weir run, two ranks, bad input.
add_test(NAME foam COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/foam_test.sh ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/test_tmp/foam)
set_tests_properties(foam PROPERTIES TIMEOUT 900 LABELS foam)

# The dam break by both methods: each particle scheme against Martin & Moyce and against interFoam.
add_test(NAME dam_break_methods COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/dam_break_methods_test.sh ${CMAKE_SOURCE_DIR} $<TARGET_FILE:mps_cli> ${CMAKE_BINARY_DIR}/test_tmp/dam_break_methods)
set_tests_properties(dam_break_methods PROPERTIES TIMEOUT 900 LABELS foam ENVIRONMENT OMP_NUM_THREADS=1)

# The dam break onto a wall: both methods' wall gauges recorded as a laboratory records them.
add_test(NAME impact COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/impact_test.sh ${CMAKE_SOURCE_DIR} $<TARGET_FILE:mps_cli> ${CMAKE_BINARY_DIR}/test_tmp/impact)
set_tests_properties(impact PROPERTIES TIMEOUT 900 LABELS foam ENVIRONMENT OMP_NUM_THREADS=1)

# A campaign on a one-node SLURM cluster: submit, status, the dependent report, a cancelled run resumed.
add_test(NAME slurm COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.sh ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/test_tmp/slurm)
set_tests_properties(slurm PROPERTIES TIMEOUT 2400 LABELS "foam;slurm")

# The documentation: every link, anchor, path and path:line in README.md and docs/, and every doc
# heading a source comment cites, exists; README.md within 200 lines; no line narrates the
# development. The checker first proves on fixtures that it fails on each kind of break.
# docs/scene-keys.md is `mps keys`'s output: the table of scene keys and model registries it documents
add_test(NAME scene_keys_doc COMMAND bash -c "$<TARGET_FILE:mps_cli> keys | diff -u ${CMAKE_SOURCE_DIR}/docs/scene-keys.md - && echo 'docs/scene-keys.md is current'")
add_test(NAME doc_links COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_links.py ${CMAKE_SOURCE_DIR})

# scripts/campaign check: the shipped coarse check passes, its broken variant fails with the named
# criteria in junit.xml, baselines, bad criteria.
add_test(NAME campaign_check COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_test.sh ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/test_tmp/campaign_check)
set_tests_properties(campaign_check PROPERTIES TIMEOUT 1200 LABELS foam ENVIRONMENT OMP_NUM_THREADS=1)

# SIGKILL after a periodic checkpoint at 10 seeded moments, closed tank and open channel: each
# continued run ends bit for bit as the uninterrupted one.
add_test(NAME kill_restart COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/kill_restart_test.py $<TARGET_FILE:mps_cli> ${CMAKE_SOURCE_DIR}
         ${CMAKE_BINARY_DIR}/test_tmp/kill_restart)
set_tests_properties(kill_restart PROPERTIES TIMEOUT 600 ENVIRONMENT OMP_NUM_THREADS=1)

# The outputs in ParaView (Debian's paraview under xvfb-run): default and XDMF readers on a short
# coarse weir by both methods, against what the runs wrote; fails when ParaView is missing.
add_test(NAME paraview COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/paraview_test.sh $<TARGET_FILE:mps_cli> ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/test_tmp/paraview)
set_tests_properties(paraview PROPERTIES TIMEOUT 300 LABELS foam ENVIRONMENT OMP_NUM_THREADS=1)
