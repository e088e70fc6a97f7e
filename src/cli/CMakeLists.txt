# fgcontrol-cli: the headless front end. The commands live in a library so
# that tests call them in-process.
add_library(fgc_cli STATIC
  CliMain.cpp
  CliOptions.cpp
  CliProgress.cpp
  SetupCommands.cpp
  ModelCommands.cpp
  RunCommand.cpp
  MergeCommand.cpp
  TrainingCommands.cpp
  TraceCommands.cpp
  MpiWorld.cpp
)
target_include_directories(fgc_cli PUBLIC ${PROJECT_SOURCE_DIR}/src)
# convert / infer read and write .fg and .uai (fgc_io).
# The modules (pendulum, HNN, Katana) are not linked: their plugins bring
# their classes and experiment runners. fgc_trainers: `train` on any setup;
# fgc_datasources: `explore`, `import-csv`, `export-csv`.
target_link_libraries(fgc_cli PUBLIC fgc_factorgraph fgc_trainers fgc_control PRIVATE fgc_error fgc_io fgc_storage)
# With MPI, `run` under mpirun shares the worlds among the ranks. Every MPI
# call is in the module fgcontrol-mpi.so, which MpiWorld.cpp loads only when
# mpirun started the process: the CLI does not link libmpi (and the seven
# libraries it pulls in), which took a large part of every start-up.
if(MPI_FOUND)
  add_library(fgc_mpi_module MODULE MpiModule.cpp)
  set_target_properties(fgc_mpi_module PROPERTIES PREFIX "" OUTPUT_NAME fgcontrol-mpi AUTOMOC OFF
                        LIBRARY_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
  target_include_directories(fgc_mpi_module PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(fgc_mpi_module PRIVATE MPI::MPI_CXX)
  # Where the program finds it: installed, from its own folder; in the build
  # tree, beside it (LIBRARY_OUTPUT_DIRECTORY above is fgcontrol-cli's folder).
  set_source_files_properties(MpiWorld.cpp PROPERTIES COMPILE_DEFINITIONS
    "FGC_MPI_MODULE_FROM_BINDIR=\"${FGC_MPI_MODULE_FROM_BINDIR}\";FGC_MPI_MODULE_NAME=\"fgcontrol-mpi.so\"")
  target_compile_definitions(fgc_cli PRIVATE FGC_HAVE_MPI_MODULE)
  target_link_libraries(fgc_cli PRIVATE ${CMAKE_DL_LIBS})
  # Built with the program, so that the build tree's fgcontrol-cli finds it.
  add_dependencies(fgc_cli fgc_mpi_module)
endif()

add_executable(fgcontrol-cli main.cpp)
target_link_libraries(fgcontrol-cli PRIVATE fgc_cli)
