add_executable(fgbench_hnn hnn_bench.cpp)
target_link_libraries(fgbench_hnn PRIVATE fgc_builtin_modules benchmark::benchmark)
