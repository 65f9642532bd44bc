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
