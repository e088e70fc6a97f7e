# `cmake --install`: the programs, the shared libraries, the public headers,
# the CMake package (find_package(FGControl), imported targets FGControl::*),
# the plugins, the desktop entry with its icon and the man pages; and the
# Debian package (cpack -G DEB). Included last by the top CMakeLists.txt.
include(CMakePackageConfigHelpers)

# The libraries an out-of-tree module builds on, by their exported names
# (FGControl::framework, ...). The static ones and fgc_error come along
# because the shared ones use them.
set(FGC_EXPORTED_LIBRARIES
  fgc_error:error fgc_storage:storage fgc_engine:engine fgc_framework:framework fgc_factorgraph:factorgraph
  fgc_datasources:datasources fgc_serial:serial fgc_trainers:trainers fgc_control:control
  fgc_pendulum:pendulum fgc_pendulum_control:pendulum_control
  fgc_katana:katana fgc_katana_control:katana_control
  fgc_worlds:worlds fgc_hnn_nodes:hnn_nodes fgc_hnn_trainers:hnn_trainers fgc_hnn_control:hnn_control
  fgc_examplemodule:examplemodule)
if(FGC_BUILD_GUI)
  list(APPEND FGC_EXPORTED_LIBRARIES fgc_gui:gui fgc_examplemodule_views:examplemodule_views
       fgc_pendulum_views:pendulum_views fgc_katana_views:katana_views fgc_hnn_views:hnn_views)
endif()

set(FGC_INSTALL_INCLUDEDIR "${CMAKE_INSTALL_INCLUDEDIR}/fgcontrol")
set(FGC_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/FGControl")
set(fgc_library_targets "")
foreach(pair IN LISTS FGC_EXPORTED_LIBRARIES)
  string(REPLACE ":" ";" pair "${pair}")
  list(GET pair 0 target)
  list(GET pair 1 exported)
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${exported})
  # The same names in the tree, so that fgcontrol_add_plugin links
  # FGControl::framework here as it does out of tree.
  add_library(FGControl::${exported} ALIAS ${target})
  list(APPEND fgc_library_targets ${target})
endforeach()

# Installed programs find the libraries in ../lib and the plugins theirs two
# folders up, without LD_LIBRARY_PATH.
file(RELATIVE_PATH fgc_bin_to_lib "${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}" "${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}")
file(RELATIVE_PATH fgc_plugins_to_lib "${CMAKE_INSTALL_PREFIX}/${FGC_PLUGIN_INSTALL_DIR}" "${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}")
set(fgc_programs fgcontrol-cli fgcontrol-pendulum-emulator fgcontrol-katana-emulator)
if(FGC_BUILD_GUI)
  list(APPEND fgc_programs fgcontrol)
endif()
set_target_properties(${fgc_programs} ${fgc_library_targets} PROPERTIES INSTALL_RPATH "$ORIGIN/${fgc_bin_to_lib}")

install(TARGETS ${fgc_programs} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
install(TARGETS ${fgc_library_targets} EXPORT FGControlTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT runtime
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT development
  INCLUDES DESTINATION ${FGC_INSTALL_INCLUDEDIR})

get_property(fgc_plugins GLOBAL PROPERTY FGC_TREE_PLUGINS)
set_target_properties(${fgc_plugins} PROPERTIES INSTALL_RPATH "$ORIGIN/${fgc_plugins_to_lib}")
install(TARGETS ${fgc_plugins} LIBRARY DESTINATION ${FGC_PLUGIN_INSTALL_DIR} COMPONENT runtime)
# fgcontrol-cli's MPI module, which it loads under mpirun (it links only MPI).
if(TARGET fgc_mpi_module)
  install(TARGETS fgc_mpi_module LIBRARY DESTINATION ${FGC_MPI_MODULE_INSTALL_DIR} COMPONENT runtime)
endif()

# The headers, as the sources include them ("framework/FWError.h", ...).
# The Python module is not part of the C++ interface.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/src/ DESTINATION ${FGC_INSTALL_INCLUDEDIR} COMPONENT development
  FILES_MATCHING PATTERN "*.h"
  PATTERN "python" EXCLUDE PATTERN "cli" EXCLUDE PATTERN "emulator" EXCLUDE)

install(EXPORT FGControlTargets NAMESPACE FGControl:: DESTINATION ${FGC_INSTALL_CMAKEDIR} COMPONENT development)
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/FGControlConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/FGControlConfig.cmake
  INSTALL_DESTINATION ${FGC_INSTALL_CMAKEDIR}
  PATH_VARS FGC_PLUGIN_INSTALL_DIR FGC_INSTALL_INCLUDEDIR)
# Plugins must be built against the very version they run in (C++ has no
# stable ABI across releases): ExactVersion.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/FGControlConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY ExactVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/FGControlConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/FGControlConfigVersion.cmake
  ${CMAKE_CURRENT_LIST_DIR}/FGControlPlugin.cmake
  DESTINATION ${FGC_INSTALL_CMAKEDIR} COMPONENT development)

# Desktop integration and manuals, where Debian looks for them.
if(FGC_BUILD_GUI)
  install(FILES ${PROJECT_SOURCE_DIR}/resources/fgcontrol.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications
    COMPONENT runtime)
  install(FILES ${PROJECT_SOURCE_DIR}/resources/icons/fgcontrol.svg
    DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps COMPONENT runtime)
endif()
install(FILES ${PROJECT_SOURCE_DIR}/docs/man/fgcontrol-cli.1 ${PROJECT_SOURCE_DIR}/docs/man/fgcontrol-pendulum-emulator.1
  ${PROJECT_SOURCE_DIR}/docs/man/fgcontrol-katana-emulator.1
  DESTINATION ${CMAKE_INSTALL_MANDIR}/man1 COMPONENT runtime)

# cpack -G DEB: one package, fgcontrol, with what Debian 12 provides as its
# dependencies (dpkg-shlibdeps reads them from the binaries when available).
set(CPACK_PACKAGE_NAME fgcontrol)
set(CPACK_PACKAGE_VENDOR "FGControl")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Build, train and run discrete factor graphs that learn to control machines")
set(CPACK_PACKAGE_CONTACT "FGControl maintainers <fgcontrol@localhost>")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
find_program(FGC_DPKG_SHLIBDEPS dpkg-shlibdeps)
if(FGC_DPKG_SHLIBDEPS)
  set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
  # The package's own libraries are found in the staging tree.
  set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS_PRIVATE_DIRS "${CMAKE_BINARY_DIR}/_CPack_Packages")
else()
  set(CPACK_DEBIAN_PACKAGE_DEPENDS
    "libqt5core5a, libqt5xml5, libqt5widgets5, libqt5svg5, libqt5charts5, libqt5concurrent5, zlib1g, libserial1, liborocos-kdl1.5, libmuparser2v5")
endif()
include(CPack)
