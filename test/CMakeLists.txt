include(GoogleTest)
add_subdirectory(unit)
