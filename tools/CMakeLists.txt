# Developer tools (not installed).
add_executable(fgc-make-examples make-examples.cpp)
target_link_libraries(fgc-make-examples PRIVATE fgc_examplemodule fgc_builtin_modules fgc_error)
add_subdirectory(plot)
add_subdirectory(hnn)
add_subdirectory(katana)
