add_executable(fgc-hnn-diagnose hnn-diagnose.cpp)
target_link_libraries(fgc-hnn-diagnose PRIVATE fgc_builtin_modules)
