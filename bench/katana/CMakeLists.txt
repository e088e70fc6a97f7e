add_executable(fgbench_katana katana_bench.cpp)
target_link_libraries(fgbench_katana PRIVATE fgc_control benchmark::benchmark)
