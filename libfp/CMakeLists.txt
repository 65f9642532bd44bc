# libfp: the fingerprint library. Sources follow the data flow:
# features → fingerprints → matching → (localization → mapping, to come).
add_library(fp
  src/feature.cpp
  src/fingerprint.cpp
  src/fingerprint_io.cpp
  src/atomic_file.cpp
  src/uncertainty.cpp
  src/fingerprint_builder.cpp
  src/cost_model.cpp
  src/matcher.cpp
  src/global_alignment.cpp
  src/min_energy.cpp
  src/json_writer.cpp
  src/config.cpp
  src/match_report.cpp
  src/truth_io.cpp
  src/panorama_geometry.cpp
)
target_include_directories(fp PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(fp PUBLIC mrpt::config mrpt::system)

# Fast exact matching (issue 8): the all-rotation engine, its bounds and the whole-map matcher.
# Only rotation_screen_avx2.cpp is compiled with -mavx2 (selected at run time with
# __builtin_cpu_supports), so the library still runs on CPUs without AVX2. The exact re-scoring
# must reproduce the reference's double arithmetic bit for bit: no FMA contraction there.
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-mavx2 FP_COMPILER_HAS_MAVX2)
target_sources(fp PRIVATE
  src/all_rotation_alignment.cpp
  src/rotation_screen_portable.cpp
  src/rotation_screen_avx2.cpp
  src/alignment_bounds.cpp
  src/map_matcher.cpp
  src/windowed_rotation_bound.cpp
)
set_source_files_properties(src/all_rotation_alignment.cpp src/rotation_screen_portable.cpp
                            src/windowed_rotation_bound.cpp
                            PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
if(FP_COMPILER_HAS_MAVX2)
  set_source_files_properties(src/rotation_screen_avx2.cpp PROPERTIES COMPILE_OPTIONS
                              "-mavx2;-ffp-contract=off")
endif()
