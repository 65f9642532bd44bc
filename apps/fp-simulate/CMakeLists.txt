add_executable(fp-simulate main.cpp)
target_link_libraries(fp-simulate PRIVATE fp_tools)
install(TARGETS fp-simulate RUNTIME DESTINATION bin)
