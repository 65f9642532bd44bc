add_executable(fp-calibrate main.cpp)
target_link_libraries(fp-calibrate PRIVATE fp_tools)
install(TARGETS fp-calibrate RUNTIME DESTINATION bin)
