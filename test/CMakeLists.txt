include(GoogleTest)
add_subdirectory(unit)
add_subdirectory(dataset)
add_subdirectory(regression)

# Every C++ source formatted with the repository's .clang-format.
add_test(NAME clang_format COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check-format)
set_tests_properties(clang_format PROPERTIES LABELS lint)
