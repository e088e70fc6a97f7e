# The pendulum data sources (§3.2.1): the base model with the exploration
# function, the simulated pendulum and the serial (libserial 1.0) pendulum
# with its wire protocol.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBSERIAL REQUIRED IMPORTED_TARGET libserial)

add_library(fgc_pendulum SHARED
  PendulumBaseModel.cpp
  PendulumDeviceWatch.cpp
  PendulumFrameDecoder.cpp
  PendulumProtocol.cpp
  PotentiometerAngleDecoder.cpp
  SerialPendulum.cpp
  SimulatedPendulum.cpp
  EnergyCodingSimulatedPendulumModel.cpp
)
target_include_directories(fgc_pendulum PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>)
target_link_libraries(fgc_pendulum PUBLIC fgc_datasources PRIVATE fgc_serial fgc_error PkgConfig::LIBSERIAL)
