add_executable(fgbench_worlds worlds_bench.cpp)
target_link_libraries(fgbench_worlds PRIVATE fgc_worlds benchmark::benchmark)
