# Atomic, checked file replacement (POSIX). Qt-free: the engine's file
# formats and the framework's setups write through it alike.
add_library(fgc_storage STATIC AtomicFile.cpp)
target_include_directories(fgc_storage PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>)
target_link_libraries(fgc_storage PRIVATE fgc_error)
