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

# The man pages against the programs' --help.
add_test(NAME install.man_pages_match_help
  COMMAND ${CMAKE_COMMAND} -DMAN=${PROJECT_SOURCE_DIR}/docs/man -DCLI=$<TARGET_FILE:fgcontrol-cli>
          -DPENDULUM=$<TARGET_FILE:fgcontrol-pendulum-emulator> -DKATANA=$<TARGET_FILE:fgcontrol-katana-emulator>
          -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckManPages.cmake)
set_tests_properties(install.man_pages_match_help PROPERTIES LABELS install TIMEOUT 60)
