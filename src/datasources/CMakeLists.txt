# Data sources: DataModel, DataVariable, recorded traces, robots and simulations.
add_library(fgc_datasources SHARED
  DataModel.cpp
  DataVariable.cpp
)
target_link_libraries(fgc_datasources PUBLIC fgc_factorgraph)
add_subdirectory(pendulum)
