# The SLAM core: the topological map and its files, the POMDP, the map update and the SLAM loop.
# It knows nothing of pictures: neither OpenCV nor mrpt::opengl (scripts/check-core-links); what
# reports on a run is the report layer's.
fp_layer(slam
  SOURCES topo_map.cpp node_grid.cpp map_io.cpp map_graph.cpp pomdp.cpp localization_options.cpp
          scan_verification.cpp odometry_frame.cpp pose_graph.cpp map_relaxation.cpp
          fingerprint_update.cpp topo_slam.cpp
  DEPS fp_events fp_matching mrpt::graphs Ceres::ceres)
