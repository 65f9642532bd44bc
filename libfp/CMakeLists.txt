# libfp: the fingerprint library, one static library per layer. The folders follow the data:
#   common → model → sensors, matching → events → slam, evaluation, calibration → report →
# pipeline → tools, with simulation beside them (fp-simulate and the tests). A layer includes headers of the
# layers it links and of no other (scripts/check-layers, ctest "lint"); each folder's README
# says what it owns. `fp` is every layer at once, for the tools and the tests.

# fp_layer(NAME SOURCES... [DEPS targets...]): the static library fp_NAME built from src/ of the calling folder,
# with its include/ public.
function(fp_layer name)
  cmake_parse_arguments(L "" "" "SOURCES;DEPS" ${ARGN})
  list(TRANSFORM L_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/src/)
  add_library(fp_${name} STATIC ${L_SOURCES})
  target_include_directories(fp_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(fp_${name} PUBLIC ${L_DEPS})
endfunction()

# MRPT's targets do not carry OpenCV's include directories: OpenCV is named separately.
add_library(fp_opencv INTERFACE)
target_include_directories(fp_opencv INTERFACE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(fp_opencv INTERFACE ${OpenCV_LIBS})

add_subdirectory(common)
add_subdirectory(model)
add_subdirectory(sensors)
add_subdirectory(matching)
add_subdirectory(events)
add_subdirectory(slam)
add_subdirectory(evaluation)
add_subdirectory(calibration)
add_subdirectory(report)
add_subdirectory(simulation)
add_subdirectory(pipeline)
add_subdirectory(tools)

add_library(fp INTERFACE)
target_link_libraries(fp INTERFACE fp_common fp_model fp_sensors fp_matching fp_events fp_slam
                                   fp_evaluation fp_calibration fp_report fp_simulation fp_pipeline
                                   fp_tools)
