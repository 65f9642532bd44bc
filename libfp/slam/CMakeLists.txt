# The topological map, its file format, the POMDP, the map update, the SLAM loop and its
# evaluation, report, plots and 3D scene.
fp_layer(slam
  SOURCES topo_map.cpp map_io.cpp pomdp.cpp fingerprint_update.cpp topo_slam.cpp slam_evaluation.cpp mapped_ground_evaluation.cpp loop_closure_evaluation.cpp slam_report.cpp slam_plots.cpp
    map_drawing.cpp map_scene.cpp map_graph.cpp
  DEPS fp_matching fp_opencv mrpt::opengl)
