# The fgcontrol editor: QtWidgets views over the headless model layers.
find_package(Qt5 5.15 REQUIRED COMPONENTS Widgets Svg Charts Concurrent)
find_package(PkgConfig REQUIRED)
pkg_check_modules(MUPARSER REQUIRED IMPORTED_TARGET muparser)
# Auto layout of the canvas (canvas/GraphLayout, the only user).
pkg_check_modules(GRAPHVIZ REQUIRED IMPORTED_TARGET libgvc libcgraph)

set(CMAKE_AUTORCC ON)

# Every view class registers itself with ViewRegistry at load time, so the
# views form a shared library (a static one would drop unreferenced views).
file(GLOB FGC_GUI_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/app/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/configuration/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/properties/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/factortable/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/jobs/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/views/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/commands/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/canvas/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/visualizers/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/dialogs/*.cpp
)

# The views of the built-in modules are libraries of their own, loaded with
# the modules' views plugins (src/plugins), so that the editor runs without
# them; their files sit beside the general views they build on.
set(FGC_PENDULUM_VIEW_SOURCES
  visualizers/ExperimentVisualizer.cpp
  visualizers/PendulumVisualizer.cpp)
set(FGC_KATANA_VIEW_SOURCES
  visualizers/KatanaArmVisualizer.cpp
  visualizers/KatanaExperimentVisualizer.cpp
  visualizers/KatanaMessagesVisualizer.cpp)
set(FGC_HNN_VIEW_SOURCES
  canvas/HnnNodeItems.cpp
  commands/HnnTrainingCommand.cpp
  commands/ToggleWallCommand.cpp
  visualizers/HnnExperimentVisualizer.cpp
  visualizers/HnnLiveRun.cpp
  visualizers/HnnPenaltyChart.cpp
  visualizers/HnnSoftRegionsVisualizer.cpp
  visualizers/HnnTrainerVisualizer.cpp
  visualizers/NavigationDrawing.cpp
  visualizers/NavigationWorldVisualizer.cpp)
foreach(source IN LISTS FGC_PENDULUM_VIEW_SOURCES FGC_KATANA_VIEW_SOURCES FGC_HNN_VIEW_SOURCES)
  list(REMOVE_ITEM FGC_GUI_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/${source})
endforeach()

add_library(fgc_gui SHARED ${FGC_GUI_SOURCES} ${CMAKE_SOURCE_DIR}/resources/fgcontrol.qrc)
target_include_directories(fgc_gui PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>)
target_link_libraries(fgc_gui
  PUBLIC fgc_framework fgc_factorgraph Qt5::Widgets Qt5::Svg Qt5::Charts Qt5::Concurrent
  PRIVATE PkgConfig::MUPARSER PkgConfig::GRAPHVIZ fgc_error fgc_io fgc_storage)
# Learning views (trainers); the experiment runners' registry takes part
# in each plugin's transaction.
target_link_libraries(fgc_gui PUBLIC fgc_trainers fgc_control)

add_library(fgc_pendulum_views SHARED ${FGC_PENDULUM_VIEW_SOURCES})
target_link_libraries(fgc_pendulum_views PUBLIC fgc_gui fgc_pendulum_control)
add_library(fgc_katana_views SHARED ${FGC_KATANA_VIEW_SOURCES})
target_link_libraries(fgc_katana_views PUBLIC fgc_gui fgc_katana_control)
add_library(fgc_hnn_views SHARED ${FGC_HNN_VIEW_SOURCES})
target_link_libraries(fgc_hnn_views PUBLIC fgc_gui fgc_hnn_control)
# For the GUI tests, which link the views rather than load their plugins.
add_library(fgc_builtin_module_views INTERFACE)
target_link_libraries(fgc_builtin_module_views INTERFACE fgc_pendulum_views fgc_katana_views fgc_hnn_views)

add_executable(fgcontrol main.cpp)
target_link_libraries(fgcontrol PRIVATE fgc_gui)
