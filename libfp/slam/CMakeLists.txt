# The topological map, its file format, the POMDP, the map update, the SLAM loop and its
# evaluation, report, plots and 3D scene.
fp_layer(slam
  SOURCES topo_map.cpp node_grid.cpp map_io.cpp pomdp.cpp fingerprint_update.cpp topo_slam.cpp slam_evaluation.cpp mapped_ground_evaluation.cpp loop_closure_evaluation.cpp slam_report.cpp slam_plots.cpp
    map_drawing.cpp map_scene.cpp map_graph.cpp
  DEPS fp_matching fp_opencv mrpt::opengl)
if(FP_SANITIZE)
  # MRPT's opengl objects require 32-byte alignment that the allocations of its own
  # Create()/deserialisation do not give (UBSan: "misaligned address" in CSphere's constructor);
  # an MRPT matter, not ours: the alignment check is off for the one file that builds a scene.
  set_source_files_properties(src/map_scene.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=alignment)
endif()
