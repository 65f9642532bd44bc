# The command-line tools as Apps (options, run, one error-to-exit-status mapping); each
# apps/<tool>/main.cpp is one line over them.
fp_layer(tools
  SOURCES app.cpp input_kind.cpp fp_match_app.cpp fp_eval_app.cpp fp_extract_app.cpp fp_calibrate_app.cpp
          fp_simulate_app.cpp topo_slam_app.cpp
  DEPS fp_pipeline fp_calibration fp_simulation)
# TCLAP ships header-only inside MRPT; SYSTEM: its headers' unused parameters are not ours to warn of.
target_include_directories(fp_tools SYSTEM PUBLIC ${TCLAP_INCLUDE_DIR})
