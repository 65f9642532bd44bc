# fp-simulate's worlds: floor plans, simulated lasers and panoramic camera, odometry, places and
# tours, CARMEN replay and rawlog writing. Beside the data flow: only fp-simulate and the tests
# use it.
find_package(ZLIB REQUIRED)
fp_layer(simulation
  SOURCES floorplan_world.cpp laser_simulator.cpp panorama_renderer.cpp odometry_model.cpp
          place_sampler.cpp room_kind.cpp tour_planner.cpp carmen_log.cpp rawlog_writer.cpp sensor_rig.cpp
          simulation.cpp omni_camera.cpp wall_appearance.cpp wall_palette.cpp realistic_appearance.cpp
          photo_replay.cpp
  DEPS fp_sensors mrpt::obs fp_opencv)
target_link_libraries(fp_simulation PRIVATE ZLIB::ZLIB)
# The real photos' wall-band statistics the realistic palette is drawn from (wall_palette.h),
# compiled in so that an installed fp-simulate needs no source tree; scripts/camera-realism
# --palette writes the file.
set(fp_wall_palette ${CMAKE_CURRENT_SOURCE_DIR}/data/wall_palette.txt)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${fp_wall_palette})
file(READ ${fp_wall_palette} FP_WALL_PALETTE_TEXT)
configure_file(src/wall_palette_statistics.cpp.in
               ${CMAKE_CURRENT_BINARY_DIR}/wall_palette_statistics.cpp @ONLY)
target_sources(fp_simulation PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/wall_palette_statistics.cpp)
