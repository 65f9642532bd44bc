# Google Benchmark programs (FP_BUILD_BENCHMARKS); speed is measured here, never in tests.

# Extraction of one sensory frame: two scans + one 1024-wide panorama (issue 4).
add_executable(fp_extraction_benchmark extraction_benchmark.cpp)
target_link_libraries(fp_extraction_benchmark PRIVATE fp benchmark::benchmark)
target_compile_definitions(fp_extraction_benchmark PRIVATE
  FP_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
