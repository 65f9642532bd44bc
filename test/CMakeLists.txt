include(GoogleTest)
add_subdirectory(support)
add_subdirectory(unit)
add_subdirectory(dataset)
add_subdirectory(fault)
add_subdirectory(regression)

# Every C++ source formatted with the repository's .clang-format.
add_test(NAME clang_format COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check-format)
set_tests_properties(clang_format PROPERTIES LABELS lint)

# No libfp layer includes a header of a layer above it (scripts/check-layers), and the check
# itself catches an upward include.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME layering COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/check-layers)
add_test(NAME layering_self_test
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/check-layers --self-test)
set_tests_properties(layering layering_self_test PROPERTIES LABELS lint)

# The SLAM core (slam and the layers below it) links neither OpenCV nor mrpt::opengl: by its
# declarations, its includes and the undefined symbols of its libraries; the report layer's
# library is the control that must be caught (scripts/check-core-links).
add_test(NAME core_links
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/check-core-links
                 --root ${PROJECT_SOURCE_DIR}
                 --archives $<TARGET_FILE:fp_common> $<TARGET_FILE:fp_model>
                            $<TARGET_FILE:fp_matching> $<TARGET_FILE:fp_events>
                            $<TARGET_FILE:fp_slam>
                 --control $<TARGET_FILE:fp_report>)
set_tests_properties(core_links PROPERTIES LABELS lint)

# Nothing tracked cites the out-of-tree design brief or the ../shared folder beside the checkout
# (scripts/check-citations: the design notes are docs/design.md; naming the data path
# ../shared/datasets stays allowed), and the check itself catches each kind of citation.
add_test(NAME citations COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/check-citations)
add_test(NAME citations_self_test
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/check-citations --self-test)
set_tests_properties(citations citations_self_test PROPERTIES LABELS lint)

# Every relative link in the tracked Markdown resolves (anchors included) and every repository
# path a page names in backticks exists (scripts/check-doc-links); the check catches each kind.
add_test(NAME doc_links COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/check-doc-links)
add_test(NAME doc_links_self_test
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/check-doc-links --self-test)
set_tests_properties(doc_links doc_links_self_test PROPERTIES LABELS lint)
