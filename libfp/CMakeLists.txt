# libfp: the fingerprint library. Sources follow the data flow:
# features → fingerprints → matching → (localization → mapping, to come).
add_library(fp
  src/feature.cpp
  src/fingerprint.cpp
  src/fingerprint_io.cpp
  src/atomic_file.cpp
  src/uncertainty.cpp
  src/fingerprint_builder.cpp
  src/cost_model.cpp
  src/matcher.cpp
  src/global_alignment.cpp
  src/min_energy.cpp
  src/json_writer.cpp
  src/config.cpp
  src/ini_schema.cpp
  src/match_report.cpp
  src/truth_io.cpp
  src/panorama_geometry.cpp
  src/place.cpp
  src/topo_map.cpp
  src/map_io.cpp
  src/pomdp.cpp
  src/fingerprint_update.cpp
  src/topo_slam.cpp
  src/slam_evaluation.cpp
  src/place_topology.cpp
  src/place_recognition.cpp
  src/slam_report.cpp
  src/slam_plots.cpp
  src/calibration.cpp
  src/experience.cpp
  src/calibration_report.cpp
  src/place_events.cpp
  src/place_event_source.cpp
  src/topo_slam_run.cpp
  src/place_descriptor.cpp
)
target_include_directories(fp PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(fp PUBLIC mrpt::config mrpt::system ${OpenCV_LIBS} Ceres::ceres)

# Feature extraction from real sensor data (issue 4): rawlogs, laser and camera features,
# panoramas, the appearance-histogram baseline and the evaluation protocol.
target_sources(fp PRIVATE
  src/rawlog_io.cpp
  src/laser_features.cpp
  src/panorama.cpp
  src/vision_features.cpp
  src/appearance_histogram.cpp
  src/place_recognition_eval.cpp
  src/extract_options.cpp
  src/place_extractor.cpp
  src/image_list.cpp
  src/extraction_run.cpp
)
target_link_libraries(fp PUBLIC mrpt::obs mrpt::maps)
# MRPT's targets do not carry OpenCV's include directories (DESIGN.md §10).
target_include_directories(fp PUBLIC ${OpenCV_INCLUDE_DIRS})
# fp-simulate (issue 3): floor-plan worlds, simulated lasers and panoramic camera, places and
# tours, CARMEN replay, rawlog writing.
find_package(ZLIB REQUIRED)
target_sources(fp PRIVATE
  src/floorplan_world.cpp
  src/laser_simulator.cpp
  src/panorama_renderer.cpp
  src/odometry_model.cpp
  src/place_sampler.cpp
  src/tour_planner.cpp
  src/carmen_log.cpp
  src/rawlog_writer.cpp
  src/sensor_rig.cpp
  src/simulation.cpp
  src/omni_camera.cpp
  src/wall_appearance.cpp
)
target_include_directories(fp PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(fp PUBLIC mrpt::obs ${OpenCV_LIBS} PRIVATE ZLIB::ZLIB)
# Fast exact matching (issue 8): the all-rotation engine, its bounds and the whole-map matcher.
# Only rotation_screen_avx2.cpp is compiled with -mavx2 and rotation_screen_avx512.cpp with
# -mavx512f -mavx512bw (each selected at run time with __builtin_cpu_supports), so the library
# still runs on CPUs without them. The exact re-scoring
# must reproduce the reference's double arithmetic bit for bit: no FMA contraction there.
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-mavx2 FP_COMPILER_HAS_MAVX2)
check_cxx_compiler_flag("-mavx512f -mavx512bw" FP_COMPILER_HAS_MAVX512BW)
target_sources(fp PRIVATE
  src/all_rotation_alignment.cpp
  src/rotation_screen_portable.cpp
  src/rotation_screen_avx2.cpp
  src/rotation_screen_avx512.cpp
  src/alignment_bounds.cpp
  src/map_matcher.cpp
  src/windowed_rotation_bound.cpp
)
set_source_files_properties(src/all_rotation_alignment.cpp src/rotation_screen_portable.cpp
                            src/windowed_rotation_bound.cpp
                            PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
if(FP_COMPILER_HAS_MAVX2)
  set_source_files_properties(src/rotation_screen_avx2.cpp PROPERTIES COMPILE_OPTIONS
                              "-mavx2;-ffp-contract=off")
endif()
if(FP_COMPILER_HAS_MAVX512BW)
  set_source_files_properties(src/rotation_screen_avx512.cpp PROPERTIES COMPILE_OPTIONS
                              "-mavx512f;-mavx512bw;-ffp-contract=off")
endif()
