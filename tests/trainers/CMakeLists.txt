add_executable(test_trainers
  CountingTrainerTest.cpp
  FactorUpdateRuleTest.cpp
  GraphTrainerTest.cpp
  GroupedEvidenceTest.cpp
  LikelihoodMaximisationTest.cpp
)
target_link_libraries(test_trainers PRIVATE fgc_trainers fgc_error GTest::gtest_main)
gtest_discover_tests(test_trainers)
