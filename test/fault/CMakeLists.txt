# The fault-injection shim (fault_injection.c): an LD_PRELOAD library that hostile_inputs.py puts
# under the tools to fail or pause their N-th write, fsync, close or rename. Test-only, C.
enable_language(C)
add_library(fp_fault_injection MODULE fault_injection.c)
target_link_libraries(fp_fault_injection PRIVATE ${CMAKE_DL_LIBS})
