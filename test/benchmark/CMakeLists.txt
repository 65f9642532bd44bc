# Google Benchmark programs (speed is measured here, never in tests).
# Their inputs come from the tests' helpers (test/support), added here when the tests are not built.
if(NOT TARGET fp_test_support)
  add_subdirectory(${PROJECT_SOURCE_DIR}/test/support ${PROJECT_BINARY_DIR}/test/support)
endif()
find_library(PARASAIL_LIBRARY parasail)
find_path(PARASAIL_INCLUDE_DIR parasail.h)

add_executable(matchers_benchmark matchers_benchmark.cpp map_benchmark.cpp slam_benchmark.cpp)
target_link_libraries(matchers_benchmark PRIVATE fp fp_test_support benchmark::benchmark)
if(PARASAIL_LIBRARY AND PARASAIL_INCLUDE_DIR)
  # parasail is the peer baseline: a SIMD Needleman-Wunsch, run once per rotation.
  target_compile_definitions(matchers_benchmark PRIVATE FP_HAVE_PARASAIL=1)
  target_include_directories(matchers_benchmark PRIVATE ${PARASAIL_INCLUDE_DIR})
  target_link_libraries(matchers_benchmark PRIVATE ${PARASAIL_LIBRARY})
else()
  message(WARNING "parasail not found: matchers_benchmark runs without the peer baseline")
endif()

if(FP_BUILD_TESTS)
  # Not a timing test: checks that the benchmark runs and that parasail agrees with our costs.
  add_test(NAME matchers_benchmark_smoke
           COMMAND matchers_benchmark --benchmark_min_time=0.001 --benchmark_filter=pairs/.*/20$|map/1000$)
  set_tests_properties(matchers_benchmark_smoke PROPERTIES LABELS bench
                       FAIL_REGULAR_EXPRESSION "ERROR OCCURRED")
endif()

# Extraction of one sensory frame: two scans + one 1024-wide panorama (issue 4).
add_executable(fp_extraction_benchmark extraction_benchmark.cpp)
target_link_libraries(fp_extraction_benchmark PRIVATE fp fp_test_support benchmark::benchmark)
target_compile_definitions(fp_extraction_benchmark PRIVATE
  FP_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
