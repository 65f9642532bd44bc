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
