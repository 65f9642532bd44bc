include(GoogleTest)
add_subdirectory(unit)
add_subdirectory(dataset)
