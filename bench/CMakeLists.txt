add_executable(fgbench fgbench.cpp)
target_link_libraries(fgbench PRIVATE fgc_engine benchmark::benchmark)
add_subdirectory(trainers)
add_subdirectory(exact)
