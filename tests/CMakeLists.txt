# Shared test helpers (#include "support/..."): suites that use them link
# fgc_test_support.
add_library(fgc_test_support INTERFACE)
target_include_directories(fgc_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})

# One test folder per source folder.
foreach(dir
    storage
    framework
    factorgraph/engine factorgraph/io factorgraph/objects factorgraph/hnn
    datasources datasources/pendulum datasources/worlds datasources/katana
    trainers control control/hnn control/katana
    emulator
    cli
    plugins
    install)
  add_subdirectory(${dir})
endforeach()
if(FGC_BUILD_GUI)
  add_subdirectory(gui)
endif()
# The Python module's pytest suite, when the module is built.
if(TARGET fgc_python)
  add_subdirectory(python)
endif()
