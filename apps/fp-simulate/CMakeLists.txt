add_executable(fp-simulate main.cpp)
target_include_directories(fp-simulate PRIVATE ${TCLAP_INCLUDE_DIR})
target_link_libraries(fp-simulate PRIVATE fp)
install(TARGETS fp-simulate RUNTIME DESTINATION bin)
