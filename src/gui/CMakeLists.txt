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

add_library(fgc_gui SHARED ${FGC_GUI_SOURCES} ${CMAKE_SOURCE_DIR}/resources/fgcontrol.qrc)
target_include_directories(fgc_gui PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>)
target_link_libraries(fgc_gui
  PUBLIC fgc_framework fgc_factorgraph Qt5::Widgets Qt5::Svg Qt5::Charts Qt5::Concurrent
  PRIVATE PkgConfig::MUPARSER PkgConfig::GRAPHVIZ fgc_error fgc_io fgc_storage)
# Learning and pendulum views: trainers, pendulum models, controllers.
target_link_libraries(fgc_gui PUBLIC fgc_control)

add_executable(fgcontrol main.cpp)
target_link_libraries(fgcontrol PRIVATE fgc_gui)
