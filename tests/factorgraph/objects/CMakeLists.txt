add_executable(test_factorgraph_objects
  FactorGraphEditingTest.cpp
  FactorGraphChangeTest.cpp
  FactorGraphSerializationTest.cpp
)
target_link_libraries(test_factorgraph_objects PRIVATE
  fgc_factorgraph fgc_examplemodule fgc_error fgc_test_support GTest::gtest_main)
gtest_discover_tests(test_factorgraph_objects)
target_compile_definitions(test_factorgraph_objects PRIVATE FGC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
