add_executable(test_engine
  CompiledGraphTest.cpp
  FactorKernelsTest.cpp
  BeliefPropagationTest.cpp
  InferenceRegistryTest.cpp
  ResidualScheduleTest.cpp
  ExactInferenceTest.cpp
  JunctionTreeTest.cpp
  MapSearchTest.cpp
  TableOpsTest.cpp
)
target_link_libraries(test_engine PRIVATE fgc_engine fgc_error GTest::gtest_main)
gtest_discover_tests(test_engine)
