# GUI tests: QTest under the offscreen platform. One executable, one CTest
# entry per test class (gui.canvas, gui.files, ...), so `ctest -R gui` runs them all.
add_executable(test_gui
  GuiTestMain.cpp
  GuiTestSupport.cpp
  AutoLayoutTest.cpp
  CanvasTest.cpp
  CanvasExportTest.cpp
  CanvasRegistryTest.cpp
  ConfigurationTest.cpp
  CoalescingTest.cpp
  FactorDialogTest.cpp
  FilesTest.cpp
  HnnCanvasTest.cpp
  HnnViewsTest.cpp
  JobRunnerTest.cpp
  KatanaViewsTest.cpp
  ModelFilesTest.cpp
  PropertiesTest.cpp
)
# ModelFilesTest reads what the editor exports (fgc_io) and imports tests/data.
target_link_libraries(test_gui PRIVATE fgc_gui fgc_builtin_module_views fgc_examplemodule_views fgc_io fgc_test_support Qt5::Test)
target_compile_definitions(test_gui PRIVATE FGC_TEST_DATA="${CMAKE_SOURCE_DIR}/tests/data")
# The serial arm's view is tested against the Katana emulator.
add_dependencies(test_gui fgcontrol-katana-emulator)
target_compile_definitions(test_gui PRIVATE FGC_KATANA_EMULATOR="$<TARGET_FILE:fgcontrol-katana-emulator>")
target_include_directories(test_gui PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
foreach(suite autolayout canvas canvasexport canvasregistry configuration coalescing factordialog files hnncanvas hnnviews jobs
              katana modelfiles properties)
  add_test(NAME gui.${suite} COMMAND test_gui ${suite})
  set_tests_properties(gui.${suite} PROPERTIES
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen;FGC_EXAMPLES=${CMAKE_SOURCE_DIR}/examples"
    TIMEOUT 120)
endforeach()

# Learning and pendulum views: their own executable.
add_executable(test_gui_learning LearningViewsTest.cpp GuiTestSupport.cpp)
target_link_libraries(test_gui_learning PRIVATE fgc_gui fgc_builtin_module_views fgc_error Qt5::Test)
target_include_directories(test_gui_learning PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME gui.learning COMMAND test_gui_learning)
set_tests_properties(gui.learning PROPERTIES
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen;FGC_EXAMPLES=${CMAKE_SOURCE_DIR}/examples"
  TIMEOUT 180)

add_test(NAME gui.screenshot_without_data
  COMMAND ${CMAKE_COMMAND} -DFGCONTROL=$<TARGET_FILE:fgcontrol> -DEXAMPLE=${CMAKE_SOURCE_DIR}/examples/default.xml
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/screenshot-without-data -P ${CMAKE_CURRENT_SOURCE_DIR}/ScreenshotWithoutData.cmake)
set_tests_properties(gui.screenshot_without_data PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT 120)
