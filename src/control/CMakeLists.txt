# Controllers and experiments that close a loop (headless).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# Orocos KDL: the numeric inverse-kinematics baseline of the Katana arm.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OROCOS_KDL REQUIRED IMPORTED_TARGET orocos-kdl)

add_library(fgc_control SHARED
  ControlLoop.cpp
  PendulumController.cpp
  PendulumEvaluation.cpp
  PendulumExperiment.cpp
  PidController.cpp
  hnn/HnnBatch.cpp
  hnn/HnnExperiment.cpp
  hnn/HnnExplorer.cpp
  hnn/HnnGraphTraining.cpp
  hnn/HnnWorldRun.cpp
  hnn/PathPenalty.cpp
  katana/KatanaController.cpp
  katana/KatanaEvaluation.cpp
  katana/KatanaExperiment.cpp
  katana/KatanaGraphBuilder.cpp
  katana/KdlBaseline.cpp
)
target_include_directories(fgc_control PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>)
# fgc_worlds: the navigation worlds of Chapter 4, linked here so that the
# front ends (which link fgc_control) register them. Eigen: eq. 4.15's solves.
target_link_libraries(fgc_control PUBLIC fgc_trainers fgc_pendulum fgc_worlds fgc_katana PRIVATE fgc_error Eigen3::Eigen PkgConfig::OROCOS_KDL)
