# Controllers and experiments that close a loop (headless). fgc_control is
# what every front end uses: the registry of experiment runners. Each
# module's controllers and experiments are a library of their own, loaded
# with the module's plugin (src/plugins).
add_library(fgc_control SHARED ExperimentRunner.cpp)
target_include_directories(fgc_control PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>)
target_link_libraries(fgc_control PUBLIC fgc_framework PRIVATE fgc_error fgc_storage)

# The pendulum (Chapter 3): the factor-graph controller, the PID baseline,
# the control loop, the evaluation and the experiment.
add_library(fgc_pendulum_control SHARED
  ControlLoop.cpp
  PendulumController.cpp
  PendulumEvaluation.cpp
  PendulumExperiment.cpp
  PendulumExperimentRunner.cpp
  PidController.cpp
)
target_include_directories(fgc_pendulum_control PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>)
target_link_libraries(fgc_pendulum_control PUBLIC fgc_control fgc_trainers fgc_pendulum PRIVATE fgc_error)

# The HNN (Chapter 4): exploration, training per world, path penalties
# (Eigen: eq. 4.15's solves), the batch over many worlds.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
add_library(fgc_hnn_control SHARED
  hnn/HnnBatch.cpp
  hnn/HnnExperiment.cpp
  hnn/HnnExperimentRunner.cpp
  hnn/HnnExplorer.cpp
  hnn/HnnGraphTraining.cpp
  hnn/HnnWorldRun.cpp
  hnn/PathPenalty.cpp
)
target_include_directories(fgc_hnn_control PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>)
target_link_libraries(fgc_hnn_control PUBLIC fgc_control fgc_hnn_trainers fgc_worlds PRIVATE fgc_error Eigen3::Eigen)

# The Katana arm (§3.7): the kinematics graph, the iterative controller, the
# evaluation against the numeric IK baseline (Orocos KDL).
find_package(PkgConfig REQUIRED)
pkg_check_modules(OROCOS_KDL REQUIRED IMPORTED_TARGET orocos-kdl)
add_library(fgc_katana_control SHARED
  katana/KatanaController.cpp
  katana/KatanaEvaluation.cpp
  katana/KatanaExperiment.cpp
  katana/KatanaExperimentRunner.cpp
  katana/KatanaGraphBuilder.cpp
  katana/KdlBaseline.cpp
)
target_include_directories(fgc_katana_control PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>)
target_link_libraries(fgc_katana_control PUBLIC fgc_control fgc_trainers fgc_katana
                      PRIVATE fgc_error Eigen3::Eigen PkgConfig::OROCOS_KDL)

# Everything of the built-in modules, for what links them directly rather
# than loading their plugins: the tests, the tools, the benchmarks, Python.
add_library(fgc_builtin_modules INTERFACE)
target_link_libraries(fgc_builtin_modules INTERFACE fgc_pendulum_control fgc_hnn_control fgc_katana_control)
