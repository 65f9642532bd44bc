include(GoogleTest)
add_subdirectory(unit)
add_subdirectory(dataset)
add_subdirectory(regression)
