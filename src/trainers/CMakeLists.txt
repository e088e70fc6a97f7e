# Trainers (§2.3.2, §3.3): GraphTrainer and the factor node trainers.
add_library(fgc_trainers SHARED
  AbstractTrainer.cpp
  CountingTrainer.cpp
  CpdConversion.cpp
  EMTrainer.cpp
  FactorBelief.cpp
  GradientAscentTrainer.cpp
  GraphTrainer.cpp
)
target_include_directories(fgc_trainers PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>)
# GraphTrainer.h includes FWError.h.
target_link_libraries(fgc_trainers PUBLIC fgc_datasources fgc_error)
target_compile_options(fgc_trainers PRIVATE -fopenmp-simd)

# The HNN module's local learning (§4.5): loaded with the module's plugin.
add_library(fgc_hnn_trainers SHARED
  hnn/HnnLearner.cpp
  hnn/HnnLearningRules.cpp
  hnn/HnnTrainer.cpp
)
target_include_directories(fgc_hnn_trainers PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>)
target_link_libraries(fgc_hnn_trainers PUBLIC fgc_trainers fgc_hnn_nodes fgc_worlds fgc_error)
# -ffp-contract=off: the wide clones of HnnVectorCode.h must not fuse
# multiply-adds, so that every CPU computes the same bits.
target_compile_options(fgc_hnn_trainers PRIVATE -fopenmp-simd $<$<CXX_COMPILER_ID:GNU>:-ffp-contract=off>)
