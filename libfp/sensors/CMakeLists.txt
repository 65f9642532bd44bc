# Rawlog reading and what the sensors give: laser features, panoramas and their vision
# features, the place type from the lasers, photo lists, a frame's fingerprint, and odometry refined by
# scan matching (MRPT's ICP).
find_package(ZLIB REQUIRED)
find_package(JPEG REQUIRED)
find_package(PNG REQUIRED)
fp_layer(sensors
  SOURCES rawlog_io.cpp converted_log_faults.cpp laser_features.cpp panorama.cpp panorama_geometry.cpp vision_features.cpp extract_options.cpp place_extractor.cpp place_topology.cpp image_list.cpp
          scan_odometry.cpp gzip_stream.cpp image_file.cpp
  DEPS fp_model mrpt::obs mrpt::maps mrpt::slam fp_opencv)
target_link_libraries(fp_sensors PRIVATE ZLIB::ZLIB JPEG::JPEG PNG::PNG)
