# The navigation worlds of Chapter 4: the plain transition table, the random
# graphs of §4.6 and grid mazes (Figs. 2.1, 4.1, 4.5).
add_library(fgc_worlds SHARED
  NavigationGraph.cpp
  WorldGenerators.cpp
)
target_include_directories(fgc_worlds PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(fgc_worlds PUBLIC fgc_datasources PRIVATE fgc_error)
