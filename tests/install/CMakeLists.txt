# `cmake --install` into a temporary prefix, the installed CLI run from
# there, and examples/plugin-example built against the installed tree and
# loaded through FGC_PLUGIN_PATH (CheckInstall.cmake).
# With MPI: the installed CLI's MPI module, and (given mpirun) that the
# installed program finds it under mpirun.
set(fgc_install_mpi "")
if(TARGET fgc_mpi_module)
  find_program(FGC_MPIRUN NAMES mpirun mpiexec HINTS ${MPIEXEC_EXECUTABLE})
  set(fgc_install_mpi -DMPI_MODULE=${FGC_MPI_MODULE_INSTALL_DIR}/fgcontrol-mpi.so)
  if(FGC_MPIRUN)
    list(APPEND fgc_install_mpi -DMPIRUN=${FGC_MPIRUN})
  endif()
endif()
add_test(NAME install.prefix_and_plugin_example
  COMMAND ${CMAKE_COMMAND} -DBUILD=${CMAKE_BINARY_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/work
          -DEXAMPLES=${PROJECT_SOURCE_DIR}/examples -DPLUGIN_DIR=${FGC_PLUGIN_INSTALL_DIR}
          -DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER} -DCXX=${CMAKE_CXX_COMPILER} ${fgc_install_mpi}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckInstall.cmake)
set_tests_properties(install.prefix_and_plugin_example PROPERTIES LABELS install TIMEOUT 300
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen;OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")

# The man pages against the programs' --help.
add_test(NAME install.man_pages_match_help
  COMMAND ${CMAKE_COMMAND} -DMAN=${PROJECT_SOURCE_DIR}/docs/man -DCLI=$<TARGET_FILE:fgcontrol-cli>
          -DPENDULUM=$<TARGET_FILE:fgcontrol-pendulum-emulator> -DKATANA=$<TARGET_FILE:fgcontrol-katana-emulator>
          -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckManPages.cmake)
set_tests_properties(install.man_pages_match_help PROPERTIES LABELS install TIMEOUT 60)
