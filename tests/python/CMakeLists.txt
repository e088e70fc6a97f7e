# The fgcontrol module's pytest suite, one CTest test per file (label
# `python`), run by the interpreter the module was built for, with the
# module from the build tree. fgcontrol-cli gives the C++ results the tests
# compare with.
set(fgc_python_tests
  test_setups
  test_graphs
  test_inference
  test_training
  test_docs
  test_install
)
foreach(name ${fgc_python_tests})
  add_test(NAME python_${name}
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/${name}.py
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(python_${name} PROPERTIES
    LABELS python
    TIMEOUT 300
    ENVIRONMENT "PYTHONPATH=$<TARGET_FILE_DIR:fgc_python>;PYTHONDONTWRITEBYTECODE=1;FGC_CLI=$<TARGET_FILE:fgcontrol-cli>;FGC_SOURCE_DIR=${PROJECT_SOURCE_DIR};FGC_BUILD_DIR=${PROJECT_BINARY_DIR};FGC_CMAKE=${CMAKE_COMMAND}")
endforeach()
