add_subdirectory(engine)
add_subdirectory(io)

# The editable factor graph: FWSerializable nodes over the engine.
add_library(fgc_factorgraph SHARED
  FactorGraph.cpp
  FactorNode.cpp
  Node.cpp
  VariableNode.cpp
)
target_link_libraries(fgc_factorgraph PUBLIC fgc_framework fgc_engine fgc_io)
