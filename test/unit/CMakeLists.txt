# Unit tests of libfp (label "unit": fast, no datasets).
add_executable(fp_unit_tests
  feature_test.cpp
  fingerprint_io_test.cpp
  uncertainty_test.cpp
  fingerprint_builder_test.cpp
  global_alignment_test.cpp
  min_energy_test.cpp
  matcher_test.cpp
  topo_slam_test.cpp
  place_topology_test.cpp
  place_recognition_test.cpp
  slam_report_test.cpp
  calibration_test.cpp
)
target_link_libraries(fp_unit_tests PRIVATE fp GTest::gtest GTest::gtest_main)
target_compile_definitions(fp_unit_tests PRIVATE FP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(fp_unit_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

# Feature extraction tests (issue 4): synthetic scans and panoramas, no datasets.
add_executable(fp_extract_tests extraction_test.cpp rawlog_io_test.cpp place_extractor_test.cpp
  extraction_run_test.cpp)
target_link_libraries(fp_extract_tests PRIVATE fp GTest::gtest GTest::gtest_main)
target_compile_definitions(fp_extract_tests PRIVATE FP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(fp_extract_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

# fp-simulate tests (issue 3): synthetic box worlds and the small_office demo world ("unit"),
# and the CARMEN replay on a real log from ../shared ("dataset").
find_package(ZLIB REQUIRED)
add_executable(fp_simulate_tests
  sensor_simulation_test.cpp
  simulation_test.cpp
)
target_include_directories(fp_simulate_tests PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(fp_simulate_tests PRIVATE fp ZLIB::ZLIB GTest::gtest GTest::gtest_main)
target_compile_definitions(fp_simulate_tests PRIVATE FP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(fp_simulate_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

add_executable(fp_simulate_dataset_tests carmen_replay_test.cpp)
target_link_libraries(fp_simulate_dataset_tests PRIVATE fp ZLIB::ZLIB GTest::gtest GTest::gtest_main)
target_compile_definitions(fp_simulate_dataset_tests PRIVATE
  FP_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
gtest_discover_tests(fp_simulate_dataset_tests PROPERTIES LABELS dataset DISCOVERY_TIMEOUT 60)

# Fast exact matching (issue 8): engine and map matcher against the reference implementation.
add_executable(fp_fast_tests
  all_rotation_alignment_test.cpp
  map_matcher_test.cpp
  windowed_rotation_bound_test.cpp
)
target_link_libraries(fp_fast_tests PRIVATE fp GTest::gtest GTest::gtest_main)
gtest_discover_tests(fp_fast_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

# The tools' frame and command lines (libfp/tools), and the layers' tests in folders of their own
# (test/unit/<layer>/).
add_executable(fp_layer_tests tools/app_test.cpp common/line_reader_test.cpp common/option_table_test.cpp common/option_structs_test.cpp)
target_link_libraries(fp_layer_tests PRIVATE fp GTest::gtest GTest::gtest_main)
target_compile_definitions(fp_layer_tests PRIVATE FP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(fp_layer_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
