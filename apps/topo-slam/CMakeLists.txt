add_executable(topo-slam main.cpp)
target_link_libraries(topo-slam PRIVATE fp_tools)
install(TARGETS topo-slam RUNTIME DESTINATION bin)
