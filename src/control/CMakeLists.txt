# Controllers and experiments that close a loop (headless).
add_library(fgc_control SHARED
  ControlLoop.cpp
  PendulumController.cpp
  PendulumEvaluation.cpp
  PendulumExperiment.cpp
  PidController.cpp
)
target_link_libraries(fgc_control PUBLIC fgc_trainers fgc_pendulum)
