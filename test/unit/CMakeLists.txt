# Unit tests of libfp (label "unit": fast, no datasets).
add_executable(fp_unit_tests
  feature_test.cpp
  fingerprint_io_test.cpp
  uncertainty_test.cpp
  fingerprint_builder_test.cpp
  global_alignment_test.cpp
  min_energy_test.cpp
  matcher_test.cpp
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
