#pragma once

#include <memory>
#include <string>
#include <vector>

// The processes of one `mpirun` launch, as fgcontrol-cli sees them. Every
// MPI call of the program is in MpiWorld.cpp, behind this interface; a build
// without MPI, and a process that mpirun did not start, see a single process
// (rank 0 of 1) and never initialise MPI.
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
// when OpenMPI's (OMPI_COMM_WORLD_SIZE, OMPI_COMM_WORLD_RANK) or PMIx's
// (PMIX_RANK) variables are set, with the rank and the number of processes
// when they are given (1 otherwise).
struct MpiLaunch {
    bool byMpirun = false;
    int rank = 0;
    int size = 1;
};
MpiLaunch mpiLaunchFromEnvironment();

// Whether this build can talk to other ranks (it was built with MPI).
bool mpiBuiltIn();

// Lives in main(): when mpirun started the process and the build has MPI,
// initialises MPI and makes processWorld() the launch's world; MPI_Finalize
// when it goes. Anything else leaves MPI alone.
class MpiSession {
public:
    MpiSession(int& argc, char**& argv);
    ~MpiSession();
    MpiSession(const MpiSession&) = delete;
    MpiSession& operator=(const MpiSession&) = delete;

private:
    std::unique_ptr<MpiWorld> world_;
};

// The world of this process: the session's, or a single process.
MpiWorld& processWorld();

}  // namespace Cli
