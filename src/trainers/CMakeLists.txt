# Trainers (§2.3.2, §3.3): GraphTrainer and the factor node trainers.
add_library(fgc_trainers SHARED
  AbstractTrainer.cpp
  CountingTrainer.cpp
  CpdConversion.cpp
  EMTrainer.cpp
  FactorBelief.cpp
  GradientAscentTrainer.cpp
  GraphTrainer.cpp
  hnn/HnnLearner.cpp
  hnn/HnnLearningRules.cpp
  hnn/HnnTrainer.cpp
)
target_include_directories(fgc_trainers PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>)
# GraphTrainer.h includes FWError.h.
target_link_libraries(fgc_trainers PUBLIC fgc_datasources fgc_worlds fgc_error)
target_compile_options(fgc_trainers PRIVATE -fopenmp-simd)
