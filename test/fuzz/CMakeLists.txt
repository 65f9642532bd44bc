# libFuzzer harnesses of the text parsers (issue 17), built only with clang and -DFP_FUZZ=ON
# (scripts/fuzz configures build-fuzz/ so): every layer is compiled with
# -fsanitize=fuzzer-no-link,address,undefined (clang's undefined includes float-cast-overflow),
# each harness links -fsanitize=fuzzer. A harness fails on a crash, a sanitizer report, a leak,
# a timeout or an exception other than fp::Error.
foreach(parser fingerprint map ini truth carmen image_list)
  add_executable(fuzz_${parser} fuzz_${parser}.cpp)
  target_link_options(fuzz_${parser} PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(fuzz_fingerprint PRIVATE fp_model)
target_link_libraries(fuzz_map PRIVATE fp_slam)
target_link_libraries(fuzz_ini PRIVATE fp_common)
target_link_libraries(fuzz_truth PRIVATE fp_common)
target_link_libraries(fuzz_carmen PRIVATE fp_simulation)
target_link_libraries(fuzz_image_list PRIVATE fp_sensors)
