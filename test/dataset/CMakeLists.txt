# Tests on real data (label "dataset"): /usr/share/mrpt/datasets and ../shared/datasets — the SENA
# rawlog, the 360° photos, the CARMEN logs replayed (carmen_replay_test: the replay itself on the
# first lines of a real log; carmen_extraction_test: extraction on the whole replays;
# loop_closure_dataset_test: topo-slam's loop closing and global localization on them;
# carmen_converted_dataset_test: the same logs through MRPT's carmen2rawlog instead;
# one_laser_place_type_dataset_test: the place type from one 180° laser;
# place_recognition_dataset_test: fp-eval's rows, matchers and peer baselines, under both
# protocols on the photos; office_rooms_dataset_test: the offices of the plans' ground-truth
# segmentations; sparse_loop_dataset_test: topo-slam's sparse loop against the dense one).
find_package(ZLIB REQUIRED)
add_executable(fp_dataset_tests
  extraction_dataset_test.cpp
  heading_dataset_test.cpp
  carmen_replay_test.cpp
  carmen_extraction_test.cpp
  carmen_converted_dataset_test.cpp
  one_laser_place_type_dataset_test.cpp
  loop_closure_dataset_test.cpp
  place_recognition_dataset_test.cpp
  office_rooms_dataset_test.cpp
  sparse_loop_dataset_test.cpp
)
target_link_libraries(fp_dataset_tests PRIVATE fp fp_test_support ZLIB::ZLIB GTest::gtest
                      GTest::gtest_main)
target_compile_definitions(fp_dataset_tests PRIVATE FP_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
gtest_discover_tests(fp_dataset_tests PROPERTIES LABELS dataset DISCOVERY_TIMEOUT 60)

# scripts/camera-realism (simulated vs real panoramas) on a few images: its output parses. Run by
# Debian's python3, which has python3-opencv and python3-numpy (exit 77, skipped, without them).
find_program(FP_DEBIAN_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(FP_DEBIAN_PYTHON3)
  add_test(NAME camera_realism
           COMMAND ${FP_DEBIAN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/camera_realism_test.py
                   ${PROJECT_BINARY_DIR})
  set_tests_properties(camera_realism PROPERTIES LABELS dataset SKIP_RETURN_CODE 77)
endif()
