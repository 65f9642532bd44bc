add_executable(topo-slam main.cpp)
target_include_directories(topo-slam PRIVATE ${TCLAP_INCLUDE_DIR})
target_link_libraries(topo-slam PRIVATE fp)
install(TARGETS topo-slam RUNTIME DESTINATION bin)
