# What reports on a run, above the SLAM core and the calibration: topo-slam's evaluation against
# the ground truth (localization, loop closing, global localization on mapped ground), its trace
# and report, its pictures (map.png, entropy.png) and 3D scene, and fp-calibrate's report and
# plot; the charts they draw on (OpenCV).
fp_layer(report
  SOURCES node_truth.cpp node_pose_error.cpp slam_evaluation.cpp mapped_ground_evaluation.cpp
          loop_closure_evaluation.cpp slam_report.cpp slam_plots.cpp map_drawing.cpp map_scene.cpp
          chart.cpp calibration_report.cpp
  DEPS fp_slam fp_calibration fp_opencv mrpt::opengl)
if(FP_SANITIZE)
  # MRPT's opengl objects require 32-byte alignment that the allocations of its own
  # Create()/deserialisation do not give (UBSan: "misaligned address" in CSphere's constructor);
  # an MRPT matter, not ours: the alignment check is off for the one file that builds a scene.
  set_source_files_properties(src/map_scene.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=alignment)
endif()
