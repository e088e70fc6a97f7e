# The navigation worlds of Chapter 4: the plain transition table, the random
# graphs of §4.6 and grid mazes (Figs. 2.1, 4.1, 4.5), and the world objects
# of a setup built on them.
add_library(fgc_worlds SHARED
  GraphWorld.cpp
  MazeWorld.cpp
  NavigationGraph.cpp
  NavigationWorld.cpp
  WorldGenerators.cpp
)
target_include_directories(fgc_worlds PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>)
target_link_libraries(fgc_worlds PUBLIC fgc_datasources PRIVATE fgc_error)
