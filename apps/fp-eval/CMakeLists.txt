add_executable(fp-eval main.cpp)
target_link_libraries(fp-eval PRIVATE fp_tools)
install(TARGETS fp-eval RUNTIME DESTINATION bin)
