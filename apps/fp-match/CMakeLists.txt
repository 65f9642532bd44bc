add_executable(fp-match main.cpp)
target_include_directories(fp-match PRIVATE ${TCLAP_INCLUDE_DIR})
target_link_libraries(fp-match PRIVATE fp)
install(TARGETS fp-match RUNTIME DESTINATION bin)
