add_executable(fp-calibrate main.cpp)
target_include_directories(fp-calibrate PRIVATE ${TCLAP_INCLUDE_DIR})
target_link_libraries(fp-calibrate PRIVATE fp)
install(TARGETS fp-calibrate RUNTIME DESTINATION bin)
