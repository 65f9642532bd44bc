# End-to-end regressions (ctest label "regression"): slower than the unit tests, run by CI.
add_executable(fp_regression_tests topo_slam_regression_test.cpp)
target_link_libraries(fp_regression_tests PRIVATE fp fp_test_support GTest::gtest GTest::gtest_main)
gtest_discover_tests(fp_regression_tests PROPERTIES LABELS regression DISCOVERY_TIMEOUT 60)

# The paper's Table 1 protocol on every shared floor plan (thresholds inside the script), and
# the paper's ordering of the three matchers on the mean over plans.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(FP_TABLE1_PLANS office_a office_b office_c lab_intel lab_a_scan Freiburg52_scan)
foreach(plan ${FP_TABLE1_PLANS})
  add_test(NAME table1_${plan}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/table1_regression.py run
                   ${plan} ${CMAKE_CURRENT_BINARY_DIR}/table1)
  set_tests_properties(table1_${plan} PROPERTIES LABELS regression FIXTURES_SETUP table1
                       ENVIRONMENT "FP_BIN_DIR=${PROJECT_BINARY_DIR}/apps")
endforeach()
add_test(NAME table1_ordering
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/table1_regression.py order
                 ${CMAKE_CURRENT_BINARY_DIR}/table1)
set_tests_properties(table1_ordering PROPERTIES LABELS regression FIXTURES_REQUIRED table1)
# The offices protocol with the realistic camera on one plan (docs/design.md "Table 1, offices
# protocol"; floors in the script's MEASURED_OFFICES).
add_test(NAME table1_offices_Freiburg52_scan
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/table1_regression.py offices
                 Freiburg52_scan ${CMAKE_CURRENT_BINARY_DIR}/table1_offices)
set_tests_properties(table1_offices_Freiburg52_scan PROPERTIES LABELS regression
                     ENVIRONMENT "FP_BIN_DIR=${PROJECT_BINARY_DIR}/apps")
# The same with the heading known to within 15° (fp-eval --heading-window), on another plan.
add_test(NAME table1_offices_known_heading_lab_intel
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/table1_regression.py
                 offices-known-heading lab_intel ${CMAKE_CURRENT_BINARY_DIR}/table1_offices)
set_tests_properties(table1_offices_known_heading_lab_intel PROPERTIES LABELS regression
                     ENVIRONMENT "FP_BIN_DIR=${PROJECT_BINARY_DIR}/apps")
# The same calibrated first on a tour of the plan (scripts/table1 --calibrate, fp-calibrate).
add_test(NAME table1_offices_calibrated_lab_intel
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/table1_regression.py
                 offices-calibrated lab_intel ${CMAKE_CURRENT_BINARY_DIR}/table1_offices)
set_tests_properties(table1_offices_calibrated_lab_intel PROPERTIES LABELS regression
                     ENVIRONMENT "FP_BIN_DIR=${PROJECT_BINARY_DIR}/apps")
# The same on lab_a_scan, whose fit would take tau below its range (fp-calibrate keeps it in).
add_test(NAME table1_offices_calibrated_lab_a_scan
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/table1_regression.py
                 offices-calibrated lab_a_scan ${CMAKE_CURRENT_BINARY_DIR}/table1_offices)
set_tests_properties(table1_offices_calibrated_lab_a_scan PROPERTIES LABELS regression
                     ENVIRONMENT "FP_BIN_DIR=${PROJECT_BINARY_DIR}/apps")
# The same on seed 3's lab_a_scan, whose tour's recognition fit recognises fewer held-out
# revisits than the base: fp-calibrate keeps the base (MostRecognising; 61.43 % with the fit).
add_test(NAME table1_offices_calibrated_seed3_lab_a_scan
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/table1_regression.py
                 offices-calibrated-seed3 lab_a_scan ${CMAKE_CURRENT_BINARY_DIR}/table1_offices)
set_tests_properties(table1_offices_calibrated_seed3_lab_a_scan PROPERTIES LABELS regression
                     ENVIRONMENT "FP_BIN_DIR=${PROJECT_BINARY_DIR}/apps")

# --tour-seed without --calibrate: no tour to draw, exit 2 with one line saying so.
add_test(NAME table1_tour_seed_needs_calibrate
         COMMAND bash -c "bash '${PROJECT_SOURCE_DIR}/scripts/table1' --floorplan plan.png --json out.json --tour-seed 5 2>&1; echo \"exit $?\"")
set_tests_properties(table1_tour_seed_needs_calibrate PROPERTIES LABELS regression
                     PASS_REGULAR_EXPRESSION "^table1: --tour-seed is the seed of --calibrate's tour[^\n]*\nexit 2\n$")

# scripts/table1-sweep refuses what it cannot run, with one line and exit 2, before any cell.
add_test(NAME table1_sweep_bad_seeds
         COMMAND bash -c "'${PROJECT_SOURCE_DIR}/scripts/table1-sweep' --out '${CMAKE_CURRENT_BINARY_DIR}/sweep' --seeds 5-1 2>&1; echo \"exit $?\"")
set_tests_properties(table1_sweep_bad_seeds PROPERTIES LABELS regression
                     PASS_REGULAR_EXPRESSION "^table1-sweep: --seeds: the range '5-1' is empty\nexit 2\n$")
add_test(NAME table1_sweep_unknown_plan
         COMMAND bash -c "'${PROJECT_SOURCE_DIR}/scripts/table1-sweep' --out '${CMAKE_CURRENT_BINARY_DIR}/sweep' --plans-dir '${PROJECT_SOURCE_DIR}/docs' --plans nowhere 2>&1; echo \"exit $?\"")
set_tests_properties(table1_sweep_unknown_plan PROPERTIES LABELS regression
                     PASS_REGULAR_EXPRESSION "^table1-sweep: --plans: 'nowhere' has no nowhere.png and nowhere_gt_segmentation.png in [^\n]*\nexit 2\n$")

# The README's "Your own data" example, run as written (exit 77: its MRPT dataset is absent).
add_test(NAME readme_own_data
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/readme_own_data.py
                 ${PROJECT_BINARY_DIR})
set_tests_properties(readme_own_data PROPERTIES LABELS regression SKIP_RETURN_CODE 77)

# The example of every tool page (apps/<tool>/README.md), run as written, and docs/outputs.md
# naming every key and column those runs wrote.
add_test(NAME tool_page_examples
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tool_page_examples.py
                 ${PROJECT_BINARY_DIR})
set_tests_properties(tool_page_examples PROPERTIES LABELS regression)

# scripts/batch (GNU parallel) on a job that runs and one that fails (exit 77: no MRPT dataset).
add_test(NAME batch_runs
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/batch_test.sh ${PROJECT_BINARY_DIR})
set_tests_properties(batch_runs PROPERTIES LABELS regression SKIP_RETURN_CODE 77)

# scripts/loop-closure-table on one shared CARMEN log and one plan (exit 77: no shared datasets).
add_test(NAME loop_closure_table
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/loop_closure_table_test.sh ${PROJECT_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR}/../shared/datasets)
set_tests_properties(loop_closure_table PROPERTIES LABELS regression SKIP_RETURN_CODE 77)

# Hostile inputs against every tool (issue 17): each case's exit status and one-line message,
# outputs never replacing devices or symlinks, injected write errors, kill -9 loops.
add_test(NAME hostile_inputs
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/hostile_inputs.py
                 ${PROJECT_BINARY_DIR})
set_tests_properties(hostile_inputs PROPERTIES LABELS regression TIMEOUT 900)

# Injected faults (issue 17, "Faults"): topo-slam, fp-extract and fp-simulate under the LD_PRELOAD
# shim of test/fault (a failed or paused write, fsync, close or rename; kill -9 in the window).
add_test(NAME injected_faults
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/injected_faults.py
                 ${PROJECT_BINARY_DIR})
set_tests_properties(injected_faults PROPERTIES LABELS regression TIMEOUT 900)

# Learning from experience pays (issue 16): fp-calibrate on a tour of office_a, then Table 1
# (offices protocol, realistic camera) on the five other plans with and without it, and
# topo-slam on a tour of office_b: calibrated at least 5 points above the default on the mean,
# every fitted bound in its physical range.
add_test(NAME calibration_pays
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/calibration_regression.py
                 ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/calibration)
set_tests_properties(calibration_pays PROPERTIES LABELS regression
                     TIMEOUT 1800 ENVIRONMENT "FP_BIN_DIR=${PROJECT_BINARY_DIR}/apps")

# The tests leave nothing in the temporary folder (test/support temp_paths.h).
add_test(NAME temp_files_removed
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/temp_files_test.sh ${PROJECT_BINARY_DIR})
set_tests_properties(temp_files_removed PROPERTIES LABELS regression)
