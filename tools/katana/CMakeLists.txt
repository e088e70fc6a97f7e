add_executable(fgc-katana-diagnose katana-diagnose.cpp)
target_link_libraries(fgc-katana-diagnose PRIVATE fgc_builtin_modules)
