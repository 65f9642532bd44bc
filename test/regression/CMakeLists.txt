# End-to-end regressions (ctest label "regression"): slower than the unit tests, run by CI.
add_executable(fp_regression_tests topo_slam_regression_test.cpp)
target_link_libraries(fp_regression_tests PRIVATE fp GTest::gtest GTest::gtest_main)
target_compile_definitions(fp_regression_tests PRIVATE FP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(fp_regression_tests PROPERTIES LABELS regression DISCOVERY_TIMEOUT 60)
