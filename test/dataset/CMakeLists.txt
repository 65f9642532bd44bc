# Tests on real data (label "dataset"): /usr/share/mrpt/datasets and ../shared/datasets.
add_executable(fp_extract_dataset_tests extraction_dataset_test.cpp)
target_link_libraries(fp_extract_dataset_tests PRIVATE fp fp_test_support GTest::gtest GTest::gtest_main)
target_compile_definitions(fp_extract_dataset_tests PRIVATE
  FP_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
gtest_discover_tests(fp_extract_dataset_tests PROPERTIES LABELS dataset DISCOVERY_TIMEOUT 60)

add_executable(fp_carmen_extraction_tests carmen_extraction_test.cpp)
target_link_libraries(fp_carmen_extraction_tests PRIVATE fp fp_test_support GTest::gtest GTest::gtest_main)
target_compile_definitions(fp_carmen_extraction_tests PRIVATE
  FP_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
gtest_discover_tests(fp_carmen_extraction_tests PROPERTIES LABELS dataset DISCOVERY_TIMEOUT 60)
