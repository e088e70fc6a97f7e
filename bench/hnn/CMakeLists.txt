add_executable(fgbench_hnn hnn_bench.cpp)
target_link_libraries(fgbench_hnn PRIVATE fgc_control benchmark::benchmark)
