# The Qt-free inference engine (see README.md).
add_library(fgc_engine STATIC
  DiscreteModel.cpp
  CompiledGraph.cpp
  FactorKernels.cpp
  BeliefPropagation.cpp
  BuiltInAlgorithms.cpp
  InferenceRegistry.cpp
  InferenceSettings.cpp
  bp/BPCore.cpp
  bp/BPSmallFactors.cpp
  bp/BetheFreeEnergy.cpp
  bp/ForestPass.cpp
  bp/LoopySchedule.cpp
  bp/MapDecoder.cpp
  bp/ParallelSchedule.cpp
  bp/ResidualSchedule.cpp
  bp/SequentialSchedule.cpp
  ExactInference.cpp
  JunctionTree.cpp
  MapSearch.cpp
  TableOps.cpp
  ThreadPool.cpp
)
target_include_directories(fgc_engine PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>)
# The kernels are plain loops: no source includes Eigen, so nothing links it.
# FWError is thrown from the sources only; no engine header includes it.
target_link_libraries(fgc_engine PUBLIC Threads::Threads PRIVATE fgc_error)
# '#pragma omp simd' only (no OpenMP runtime): lets the kernels' reductions
# vectorise deterministically without -ffast-math.
target_compile_options(fgc_engine PRIVATE -fopenmp-simd)
