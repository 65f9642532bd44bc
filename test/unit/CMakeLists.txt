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

# Fast exact matching (issue 8): engine and map matcher against the reference implementation.
add_executable(fp_fast_tests
  all_rotation_alignment_test.cpp
  map_matcher_test.cpp
  windowed_rotation_bound_test.cpp
)
target_link_libraries(fp_fast_tests PRIVATE fp GTest::gtest GTest::gtest_main)
gtest_discover_tests(fp_fast_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
