# Shared test helpers: #include "support/...".
include_directories(${CMAKE_CURRENT_SOURCE_DIR})

# One test folder per source folder; each is added once it exists, so that a
# partly landed layer never breaks the build.
foreach(dir
    framework
    factorgraph/engine factorgraph/io factorgraph/objects
    datasources datasources/pendulum
    trainers control
    cli)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
if(FGC_BUILD_GUI AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/gui/CMakeLists.txt)
  add_subdirectory(gui)
endif()
