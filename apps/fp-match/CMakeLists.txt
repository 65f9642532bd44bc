add_executable(fp-match main.cpp)
target_link_libraries(fp-match PRIVATE fp_tools)
install(TARGETS fp-match RUNTIME DESTINATION bin)
