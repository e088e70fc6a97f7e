# What the serial devices share (SerialPendulum, SerialKatana): opening a
# port exclusively with clear errors, and closing one whose device is gone.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBSERIAL REQUIRED IMPORTED_TARGET libserial)

add_library(fgc_serial SHARED SerialLine.cpp)
target_include_directories(fgc_serial PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>)
target_link_libraries(fgc_serial PUBLIC fgc_error PRIVATE PkgConfig::LIBSERIAL)
