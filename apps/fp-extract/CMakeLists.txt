add_executable(fp-extract main.cpp)
target_include_directories(fp-extract PRIVATE ${TCLAP_INCLUDE_DIR})
target_link_libraries(fp-extract PRIVATE fp)
install(TARGETS fp-extract RUNTIME DESTINATION bin)
