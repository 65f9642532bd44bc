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
)
target_include_directories(fp PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(fp PUBLIC mrpt::config mrpt::system)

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
target_link_libraries(fp PUBLIC mrpt::obs mrpt::maps ${OpenCV_LIBS})
target_include_directories(fp PUBLIC ${OpenCV_INCLUDE_DIRS})
