# GUI tests: QTest under the offscreen platform. One executable, one CTest
# entry per test class (gui.canvas, gui.files, ...), so `ctest -R gui` runs them all.
add_executable(test_gui
  GuiTestMain.cpp
  GuiTestSupport.cpp
  CanvasTest.cpp
  ConfigurationTest.cpp
  CoalescingTest.cpp
  FactorDialogTest.cpp
  FilesTest.cpp
  PropertiesTest.cpp
)
target_link_libraries(test_gui PRIVATE fgc_gui Qt5::Test)
target_include_directories(test_gui PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
foreach(suite canvas configuration coalescing factordialog files properties)
  add_test(NAME gui.${suite} COMMAND test_gui ${suite})
  set_tests_properties(gui.${suite} PROPERTIES
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen;FGC_EXAMPLES=${CMAKE_SOURCE_DIR}/examples"
    TIMEOUT 120)
endforeach()
