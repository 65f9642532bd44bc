# The tools' configuration (one INI, a section per component) and their runs.
fp_layer(pipeline
  SOURCES config.cpp place_event_source.cpp extraction_run.cpp topo_slam_run.cpp
          calibration_run.cpp colour_weight_run.cpp
  DEPS fp_sensors fp_events fp_slam fp_evaluation fp_calibration fp_report)
# Two INI files compiled in, so that an installed tool needs no source tree; re-generated when
# either changes. The commented defaults, apps/topo-slam/topo-slam.ini (DefaultConfigText in
# config.h): the base that fp-calibrate writes its fit into when no -c is given. The profile for
# real 360° photos, apps/fp-extract/photos.ini (PhotosProfile): what fp-extract --images starts
# from.
set(fp_default_ini ${PROJECT_SOURCE_DIR}/apps/topo-slam/topo-slam.ini)
set(fp_photos_ini ${PROJECT_SOURCE_DIR}/apps/fp-extract/photos.ini)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${fp_default_ini} ${fp_photos_ini})
file(READ ${fp_default_ini} FP_DEFAULT_CONFIG_TEXT)
file(READ ${fp_photos_ini} FP_PHOTOS_PROFILE_TEXT)
configure_file(src/compiled_in_configs.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/compiled_in_configs.cpp
               @ONLY)
target_sources(fp_pipeline PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/compiled_in_configs.cpp)
