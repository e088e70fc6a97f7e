# Interchange file formats (.fg, .uai, .evid) for the engine's DiscreteModel.
# Qt-free, like the engine.
add_library(fgc_io STATIC
  FgFormat.cpp
  UaiFormat.cpp
  TextScanner.cpp
)
target_include_directories(fgc_io PUBLIC ${PROJECT_SOURCE_DIR}/src)
# The headers declare FWError-throwing functions over DiscreteModel.
target_link_libraries(fgc_io PUBLIC fgc_engine fgc_error PRIVATE fgc_storage)
