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
)
target_include_directories(fp PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(fp PUBLIC mrpt::config mrpt::system ${OpenCV_LIBS} Ceres::ceres)
# MRPT's targets do not carry OpenCV's include directories (DESIGN.md §10).
target_include_directories(fp PUBLIC ${OpenCV_INCLUDE_DIRS})
