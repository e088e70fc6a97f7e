# Plugins that must be refused, each for its own reason, beside one that
# loads; CheckPluginRefusals.cmake runs fgcontrol-cli over the folder.
set(FGC_TEST_PLUGIN_DIR ${CMAKE_CURRENT_BINARY_DIR}/folder)
set(test_plugins "")
macro(fgc_test_plugin target name file)
  fgcontrol_add_plugin(${target} NAME ${name} CLASSES ${ARGN} SOURCES ${file} TestPluginClasses.h)
  target_link_libraries(${target} PRIVATE fgc_framework)
  set_target_properties(${target} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${FGC_TEST_PLUGIN_DIR})
  list(APPEND test_plugins ${target})
endmacro()
fgc_test_plugin(fgc_test_plugin_good goodplugin GoodPlugin.cpp GoodPluginThing)
fgc_test_plugin(fgc_test_plugin_throwing throwing ThrowingPlugin.cpp ThrowingThing)
fgc_test_plugin(fgc_test_plugin_duplicate duplicate DuplicatePlugin.cpp HalfRegisteredThing)

# Hand-written metadata for another framework version.
add_library(fgc_test_plugin_wrongversion MODULE WrongVersionPlugin.cpp TestPluginClasses.h)
set_target_properties(fgc_test_plugin_wrongversion PROPERTIES PREFIX "" OUTPUT_NAME wrongversion AUTOMOC ON
  LIBRARY_OUTPUT_DIRECTORY ${FGC_TEST_PLUGIN_DIR})
target_link_libraries(fgc_test_plugin_wrongversion PRIVATE fgc_framework)
list(APPEND test_plugins fgc_test_plugin_wrongversion)

add_library(fgc_test_randomlib SHARED RandomLibrary.cpp)
set_target_properties(fgc_test_randomlib PROPERTIES PREFIX "" OUTPUT_NAME randomlib
  LIBRARY_OUTPUT_DIRECTORY ${FGC_TEST_PLUGIN_DIR})
list(APPEND test_plugins fgc_test_randomlib)
# A text file that only has the name of a plugin.
file(WRITE ${FGC_TEST_PLUGIN_DIR}/notaplugin.so "This is a text file, not a shared library.\n")

# The editor refuses a plugin of views that registers a view twice.
set(editor "")
if(FGC_BUILD_GUI)
  fgcontrol_add_plugin(fgc_test_plugin_duplicateviews NAME duplicateviews HOST editor SOURCES DuplicateViewsPlugin.cpp)
  target_link_libraries(fgc_test_plugin_duplicateviews PRIVATE fgc_gui)
  set_target_properties(fgc_test_plugin_duplicateviews PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${FGC_TEST_PLUGIN_DIR})
  list(APPEND test_plugins fgc_test_plugin_duplicateviews)
  set(editor -DEDITOR=$<TARGET_FILE:fgcontrol> -DWORK=${CMAKE_CURRENT_BINARY_DIR}/editor)
endif()

add_custom_target(fgc_test_plugins ALL DEPENDS ${test_plugins})
add_test(NAME plugins.refusals
  COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:fgcontrol-cli> ${editor} -DFOLDER=${FGC_TEST_PLUGIN_DIR}
          -DBUILD_PLUGINS=${FGC_BUILD_PLUGIN_DIR} -DSETUPS=${CMAKE_CURRENT_SOURCE_DIR}
          -DVERSION=${PROJECT_VERSION} -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckPluginRefusals.cmake)
set_tests_properties(plugins.refusals PROPERTIES LABELS plugins TIMEOUT 120 ENVIRONMENT "QT_QPA_PLATFORM=offscreen")

# Outside the build tree, one folder per build tree.
string(MD5 fgc_build_tree_hash "${CMAKE_BINARY_DIR}")
add_test(NAME plugins.builtin_modules
  COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:fgcontrol-cli> -DBUILD_PLUGINS=${FGC_BUILD_PLUGIN_DIR}
          -DMETADATA=${CMAKE_BINARY_DIR}/src/plugins -DEXAMPLES=${PROJECT_SOURCE_DIR}/examples -DWORK=/tmp/fgc-builtin-modules-${fgc_build_tree_hash}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckBuiltinModules.cmake)
set_tests_properties(plugins.builtin_modules PROPERTIES LABELS plugins TIMEOUT 300)
