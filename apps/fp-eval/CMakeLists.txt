add_executable(fp-eval main.cpp)
target_include_directories(fp-eval PRIVATE ${TCLAP_INCLUDE_DIR})
target_link_libraries(fp-eval PRIVATE fp)
install(TARGETS fp-eval RUNTIME DESTINATION bin)
