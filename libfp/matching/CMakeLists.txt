# Matching fingerprints: the cost model, the matchers (global alignment with and without
# uncertainty, minimum energy), the exact all-rotation engine and the whole-map matcher; and
# the alignment of two places' laser scans (MRPT's ICP) that checks a revisit.
# src/fast/ (and include/fp/matching/fast/) is private to this layer: the SIMD screening
# kernels and the bounds that prune safely.
#
# Only rotation_screen_avx2.cpp is compiled with -mavx2 and rotation_screen_avx512.cpp with
# -mavx512f -mavx512bw (each selected at run time with __builtin_cpu_supports), so the library
# still runs on CPUs without them. The exact re-scoring must reproduce the reference's double
# arithmetic bit for bit: no FMA contraction there.
fp_layer(matching
  SOURCES cost_model.cpp matcher.cpp ring_matcher.cpp global_alignment.cpp min_energy.cpp
          heading_window.cpp
          match_report.cpp
          all_rotation_alignment.cpp map_matcher.cpp scan_alignment.cpp
          fast/rotation_screen_portable.cpp fast/rotation_screen_avx2.cpp
          fast/rotation_screen_avx512.cpp fast/alignment_bounds.cpp
          fast/windowed_rotation_bound.cpp
  DEPS fp_model mrpt::maps mrpt::slam)
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-mavx2 FP_COMPILER_HAS_MAVX2)
check_cxx_compiler_flag("-mavx512f -mavx512bw" FP_COMPILER_HAS_MAVX512BW)
set_source_files_properties(src/all_rotation_alignment.cpp src/fast/rotation_screen_portable.cpp
                            src/fast/windowed_rotation_bound.cpp
                            PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
if(FP_COMPILER_HAS_MAVX2)
  set_source_files_properties(src/fast/rotation_screen_avx2.cpp PROPERTIES COMPILE_OPTIONS
                              "-mavx2;-ffp-contract=off")
endif()
if(FP_COMPILER_HAS_MAVX512BW)
  set_source_files_properties(src/fast/rotation_screen_avx512.cpp PROPERTIES COMPILE_OPTIONS
                              "-mavx512f;-mavx512bw;-ffp-contract=off")
endif()
