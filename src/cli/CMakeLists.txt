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
# With MPI, `run` under mpirun shares the worlds among the ranks; every MPI
# call is in MpiWorld.cpp.
if(MPI_FOUND)
  target_compile_definitions(fgc_cli PRIVATE FGC_HAVE_MPI)
  target_link_libraries(fgc_cli PRIVATE MPI::MPI_CXX)
endif()

add_executable(fgcontrol-cli main.cpp)
target_link_libraries(fgcontrol-cli PRIVATE fgc_cli)
