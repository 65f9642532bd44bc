add_executable(fp-extract main.cpp)
target_link_libraries(fp-extract PRIVATE fp_tools)
install(TARGETS fp-extract RUNTIME DESTINATION bin)
