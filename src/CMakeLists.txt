# Layers, lowest first; a layer may only use the ones above it in this list.
# Every target names what it uses: its own headers are found through its
# target_include_directories (all includes are relative to src/, e.g.
# "framework/FWError.h"), and nothing is on a global include path.

# FWError, the one error type, is header-only and Qt-free, so the lowest
# layers (storage, the engine, io) throw it too. Every target that includes
# framework/FWError.h links fgc_error.
add_library(fgc_error INTERFACE)
target_include_directories(fgc_error INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)

add_subdirectory(storage)
add_subdirectory(framework)
add_subdirectory(factorgraph)
add_subdirectory(datasources)
add_subdirectory(trainers)
add_subdirectory(control)
add_subdirectory(emulator)
add_subdirectory(examplemodule)
add_subdirectory(cli)
if(FGC_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(FGC_BUILD_GUI)
  add_subdirectory(gui)
endif()
add_subdirectory(plugins)
