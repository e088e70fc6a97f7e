# fgc-plot: the SVG figures of docs/results-pendulum.md from the files that
# `fgcontrol-cli run --results ... --series DIR` writes (needs QtGui, QtSvg).
find_package(Qt5 5.15 COMPONENTS Gui Svg)
if(Qt5Gui_FOUND AND Qt5Svg_FOUND)
  add_executable(fgc-plot fgc-plot.cpp)
  target_link_libraries(fgc-plot PRIVATE Qt5::Gui Qt5::Svg fgc_storage fgc_error)
else()
  message(STATUS "fgc-plot not built: QtGui/QtSvg not found")
endif()
