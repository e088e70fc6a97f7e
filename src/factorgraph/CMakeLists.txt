add_subdirectory(engine)
add_subdirectory(io)

# The editable factor graph: FWSerializable nodes over the engine.
add_library(fgc_factorgraph SHARED
  FactorGraph.cpp
  FactorNode.cpp
  Node.cpp
  VariableNode.cpp
)
target_include_directories(fgc_factorgraph PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>)
# The file formats (fgc_io) are not used here: whoever reads or writes
# .fg / .uai links fgc_io itself (the CLI, its tests, the fuzzers, fgbench).
target_link_libraries(fgc_factorgraph PUBLIC fgc_framework fgc_engine fgc_error)

# The HNN module's node types (§4.4) and their builder: a library of their
# own, loaded with the module's plugin.
add_library(fgc_hnn_nodes SHARED
  hnn/HnnGraphBinding.cpp
  hnn/HnnGraphBuilder.cpp
  hnn/HnnMessageRules.cpp
  hnn/HnnNetwork.cpp
  hnn/HnnNodes.cpp
)
target_include_directories(fgc_hnn_nodes PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>)
target_link_libraries(fgc_hnn_nodes PUBLIC fgc_factorgraph PRIVATE fgc_error)
# The HNN's message kernels use '#pragma omp simd' as the engine's do.
# -ffp-contract=off: the wide clones of HnnVectorCode.h must not fuse
# multiply-adds, so that every CPU computes the same bits.
target_compile_options(fgc_hnn_nodes PRIVATE -fopenmp-simd $<$<CXX_COMPILER_ID:GNU>:-ffp-contract=off>)
# The HNN's dense contractions are matrix-vector products (Eigen's kernels).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
target_link_libraries(fgc_hnn_nodes PRIVATE Eigen3::Eigen)
