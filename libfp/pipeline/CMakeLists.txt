# The tools' configuration (one INI, a section per component) and their runs.
fp_layer(pipeline
  SOURCES config.cpp extraction_run.cpp topo_slam_run.cpp
  DEPS fp_events fp_slam fp_evaluation)
