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
target_link_libraries(fgc_trainers PUBLIC fgc_datasources)
