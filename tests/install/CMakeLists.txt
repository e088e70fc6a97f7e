# `cmake --install` into a temporary prefix, the installed CLI run from
# there, and examples/plugin-example built against the installed tree and
# loaded through FGC_PLUGIN_PATH (CheckInstall.cmake).
add_test(NAME install.prefix_and_plugin_example
  COMMAND ${CMAKE_COMMAND} -DBUILD=${CMAKE_BINARY_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/work
          -DEXAMPLES=${PROJECT_SOURCE_DIR}/examples -DPLUGIN_DIR=${FGC_PLUGIN_INSTALL_DIR}
          -DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER} -DCXX=${CMAKE_CXX_COMPILER}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckInstall.cmake)
set_tests_properties(install.prefix_and_plugin_example PROPERTIES LABELS install TIMEOUT 300
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
