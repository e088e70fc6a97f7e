# Data sources: DataModel, DataVariable, recorded traces, robots and simulations.
add_library(fgc_datasources SHARED
  DataModel.cpp
  DataVariable.cpp
  TraceCsv.cpp
)
target_include_directories(fgc_datasources PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>)
target_link_libraries(fgc_datasources PUBLIC fgc_factorgraph PRIVATE fgc_error fgc_storage)
add_subdirectory(serial)
add_subdirectory(pendulum)
add_subdirectory(worlds)
add_subdirectory(katana)
