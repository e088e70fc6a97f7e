#pragma once

#include "cli/MpiWorld.h"

// The MPI module (fgcontrol-mpi.so): the only code that links MPI. The CLI
// loads it with dlopen when mpirun started the process, so that no other
// start maps libmpi and the libraries it pulls in. Module and program come
// from the same build, so a C++ object may cross between them.
#define FGC_MPI_MODULE_START "fgcMpiModuleStart_v1"
#define FGC_MPI_MODULE_FINISH "fgcMpiModuleFinish_v1"

extern "C" {
// Initialises MPI (only the main thread calls it) and returns the launch's world.
Cli::MpiWorld* fgcMpiModuleStart_v1(int* argc, char*** argv);
// Destroys the world, then MPI_Finalize.
void fgcMpiModuleFinish_v1(Cli::MpiWorld* world);
}
