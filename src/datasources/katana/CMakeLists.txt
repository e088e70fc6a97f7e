# The Katana arm of §3.7: KNI's kinematics of the 6M180, the collision
# filter, the base model with recording and reaching movements, the
# simulated arm, and the serial arm (libserial 1.0) with its wire protocol.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBSERIAL REQUIRED IMPORTED_TARGET libserial)

add_library(fgc_katana SHARED
  KatanaBaseModel.cpp
  KatanaKinematics.cpp
  KatanaProtocol.cpp
  SerialKatana.cpp
  SimulatedKatana.cpp
)
target_include_directories(fgc_katana PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>)
target_link_libraries(fgc_katana PUBLIC fgc_datasources PRIVATE fgc_serial fgc_error PkgConfig::LIBSERIAL)
