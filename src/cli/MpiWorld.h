#pragma once

#include <string>
#include <vector>

// The processes of one `mpirun` launch, as fgcontrol-cli sees them. Every
// MPI call of the program is in the MPI module (MpiModule.cpp, loaded only
// under mpirun), behind this interface; a build without MPI, and a process
// that mpirun did not start, see a single process (rank 0 of 1) and never
// load or initialise MPI.
namespace Cli {

class MpiWorld {
public:
    virtual ~MpiWorld() = default;
    virtual int rank() const = 0;       // 0 .. size() - 1
    virtual int size() const = 0;       // processes in the launch
    virtual int localSize() const = 0;  // of those, on this machine (they share its cores)
    // Collective: every rank calls it once with its text (any length). Rank
    // 0 gets every rank's text in rank order; the other ranks get nothing.
    virtual std::vector<std::string> gatherAtRoot(const std::string& text) = 0;
    // Collective: every rank gets rank 0's value.
    virtual int shareFromRoot(int value) = 0;
};

// One process without MPI.
class SingleProcessWorld final : public MpiWorld {
public:
    int rank() const override { return 0; }
    int size() const override { return 1; }
    int localSize() const override { return 1; }
    std::vector<std::string> gatherAtRoot(const std::string& text) override { return {text}; }
    int shareFromRoot(int value) override { return value; }
};

// What the environment says about how the process was started: by mpirun
// when OpenMPI's (OMPI_COMM_WORLD_SIZE, OMPI_COMM_WORLD_RANK), PMIx's
// (PMIX_RANK) or PMI's (PMI_RANK, PMI_SIZE: MPICH's launcher) variables are
// set, with the rank and the number of processes when they are given (1
// otherwise).
struct MpiLaunch {
    bool byMpirun = false;
    int rank = 0;
    int size = 1;
};
MpiLaunch mpiLaunchFromEnvironment();

// Whether this build can talk to other ranks (it was built with MPI, and
// so with the MPI module).
bool mpiBuiltIn();

// Lives in main(): when mpirun started the process and the build has MPI,
// loads the MPI module, initialises MPI and makes processWorld() the
// launch's world; MPI_Finalize when it goes. Anything else leaves MPI
// alone. A module that cannot be loaded is not fatal here: the process is
// a single one, and `run` refuses with whyNoMpiWorld() when the launch has
// several processes.
class MpiSession {
public:
    MpiSession(int& argc, char**& argv);
    ~MpiSession();
    MpiSession(const MpiSession&) = delete;
    MpiSession& operator=(const MpiSession&) = delete;

private:
    MpiWorld* world_ = nullptr;
    void (*finish_)(MpiWorld*) = nullptr;
};

// The world of this process: the session's, or a single process.
MpiWorld& processWorld();

// Why processWorld() is a single process although the launch has several,
// as the end of "started by mpirun as N processes, but ...".
std::string whyNoMpiWorld();

}  // namespace Cli
