# fp_test_support: what the unit, dataset and regression tests and the benchmarks share — random
# fingerprints and noisy copies, synthetic scans, panoramas and box worlds, reading rawlogs back,
# hand-made maps, the small office world, temporary paths, launching a tool, the source folder.
# One concept per header (include/fp/test/, namespace fp::test). No GoogleTest in here: the
# benchmarks link it.
add_library(fp_test_support STATIC
  src/box_worlds.cpp
  src/extracted_like_fingerprints.cpp
  src/hand_made_maps.cpp
  src/labelled_fingerprints.cpp
  src/launch_app.cpp
  src/noisy_copies.cpp
  src/random_fingerprints.cpp
  src/rawlog_content.cpp
  src/refound_rate.cpp
  src/small_office.cpp
  src/source_dir.cpp
  src/synthetic_panoramas.cpp
  src/synthetic_scans.cpp
  src/temp_paths.cpp
)
target_include_directories(fp_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(fp_test_support PUBLIC fp)
target_compile_definitions(fp_test_support PRIVATE FP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
