add_executable(fgbench_exact exact_bench.cpp)
target_link_libraries(fgbench_exact PRIVATE fgc_io benchmark::benchmark)
target_compile_definitions(fgbench_exact PRIVATE FGC_UAI_DIR="${PROJECT_SOURCE_DIR}/tests/data/uai")
