# Unit tests of libfp (label "unit": fast, no datasets), in folders that mirror the library:
# test/unit/<layer>/<name>_test.cpp tests fp/<layer>/<name>.h. One executable per layer,
# fp_<layer>_tests, on the shared helpers of test/support (fp_test_support).

# fp_unit_tests(LAYER SOURCES...): the executable fp_LAYER_tests from LAYER/SOURCES, every test
# of it registered with ctest under the label "unit".
function(fp_unit_tests layer)
  list(TRANSFORM ARGN PREPEND ${layer}/)
  add_executable(fp_${layer}_tests ${ARGN})
  target_link_libraries(fp_${layer}_tests PRIVATE fp fp_test_support GTest::gtest GTest::gtest_main)
  gtest_discover_tests(fp_${layer}_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
endfunction()

fp_unit_tests(common allocation_cap_test.cpp line_reader_test.cpp option_table_test.cpp option_structs_test.cpp pose_test.cpp
  truth_track_test.cpp atomic_file_test.cpp error_text_test.cpp strict_number_test.cpp
  truth_io_test.cpp ini_edit_test.cpp gzip_bytes_test.cpp file_kind_test.cpp)
fp_unit_tests(model
  feature_test.cpp
  uncertainty_test.cpp
  fingerprint_builder_test.cpp
  fingerprint_io_test.cpp
  packed_fingerprint_test.cpp
)
fp_unit_tests(sensors
  rawlog_io_test.cpp
  converted_log_faults_test.cpp
  laser_features_test.cpp
  panorama_geometry_test.cpp
  panorama_test.cpp
  vision_features_test.cpp
  image_list_test.cpp
  place_topology_test.cpp
  place_extractor_test.cpp
  scan_odometry_test.cpp
)
# fast/: the matching layer's private bounds, tested against the reference alignment.
fp_unit_tests(matching
  cost_model_test.cpp
  matcher_test.cpp
  ring_matcher_test.cpp
  global_alignment_test.cpp
  min_energy_test.cpp
  heading_window_test.cpp
  all_rotation_alignment_test.cpp
  map_matcher_test.cpp
  match_report_test.cpp
  scan_alignment_test.cpp
  fast/alignment_bounds_test.cpp
  fast/windowed_rotation_bound_test.cpp
)
fp_unit_tests(slam
  map_io_test.cpp
  pomdp_test.cpp
  fingerprint_update_test.cpp
  topo_slam_test.cpp
  topo_slam_scans_test.cpp
  topo_slam_scale_test.cpp
  pose_graph_test.cpp
  scan_verification_test.cpp
  map_graph_test.cpp
)
fp_unit_tests(events place_event_trigger_test.cpp place_event_detector_test.cpp)
fp_unit_tests(evaluation recognition_protocol_test.cpp rankers_test.cpp recognition_sets_test.cpp
  recognition_report_test.cpp appearance_histogram_test.cpp
  fourier_signature_test.cpp place_descriptor_test.cpp visual_vocabulary_test.cpp
  bag_of_words_test.cpp recommended_recogniser_test.cpp)
fp_unit_tests(calibration experience_test.cpp calibration_test.cpp discriminative_fit_test.cpp
  colour_weight_fit_test.cpp)
target_compile_definitions(fp_calibration_tests PRIVATE
  FP_CALIBRATION_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/calibration/data")
fp_unit_tests(report node_pose_error_test.cpp slam_report_test.cpp slam_evaluation_test.cpp loop_closure_evaluation_test.cpp
  map_scene_test.cpp calibration_report_test.cpp)
# Synthetic box worlds and the small_office demo world.
fp_unit_tests(simulation
  floorplan_world_test.cpp
  laser_simulator_test.cpp
  panorama_renderer_test.cpp
  omni_camera_test.cpp
  carmen_log_test.cpp
  photo_replay_test.cpp
  sensor_rig_test.cpp
  simulation_test.cpp
  room_kind_test.cpp
  realistic_appearance_test.cpp
  wall_palette_test.cpp
)
find_package(ZLIB REQUIRED)
target_link_libraries(fp_simulation_tests PRIVATE ZLIB::ZLIB)  # carmen_log_test writes gzip
target_link_libraries(fp_common_tests PRIVATE ZLIB::ZLIB)  # gzip_bytes_test inflates
fp_unit_tests(pipeline config_test.cpp extraction_run_test.cpp calibration_run_test.cpp)
fp_unit_tests(tools app_test.cpp apps_test.cpp option_letters_test.cpp help_test.cpp)
if(FP_SANITIZE)
  # As libfp/report/CMakeLists.txt: MRPT's opengl objects are allocated misaligned by MRPT itself.
  set_source_files_properties(report/map_scene_test.cpp PROPERTIES COMPILE_OPTIONS
                              -fno-sanitize=alignment)
endif()
