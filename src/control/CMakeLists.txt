# Controllers and experiments that close a loop (headless).
add_library(fgc_control SHARED
  ControlLoop.cpp
  PendulumController.cpp
  PendulumEvaluation.cpp
  PendulumExperiment.cpp
  PidController.cpp
)
target_include_directories(fgc_control PUBLIC ${PROJECT_SOURCE_DIR}/src)
# fgc_worlds: the navigation worlds of Chapter 4, linked here so that the
# front ends (which link fgc_control) register them.
target_link_libraries(fgc_control PUBLIC fgc_trainers fgc_pendulum fgc_worlds PRIVATE fgc_error)
