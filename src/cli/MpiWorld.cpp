// Who started the process, and the MPI module loaded when mpirun did. No
// MPI call is here: they are all in the module (MpiModule.cpp).
#include "cli/MpiWorld.h"

#ifdef FGC_HAVE_MPI_MODULE
#include "cli/MpiModule.h"

#include <dlfcn.h>
#include <sys/stat.h>
#include <unistd.h>
#endif

#include <cerrno>
#include <cstdlib>
#include <limits>

namespace Cli {

namespace {

// A whole non-negative decimal number, or -1.
int environmentNumber(const char* name) {
    const char* text = std::getenv(name);
    if (!text || !*text) return -1;
    errno = 0;
    char* end = nullptr;
    const long value = std::strtol(text, &end, 10);
    if (errno != 0 || *end != '\0' || value < 0 || value > std::numeric_limits<int>::max()) return -1;
    return static_cast<int>(value);
}

MpiWorld* sessionWorld = nullptr;
std::string sessionProblem;  // why the session has no world, when it tried

#ifdef FGC_HAVE_MPI_MODULE
// The program's own folder, from the kernel (main() runs before Qt knows it).
std::string programFolder() {
    std::string path(4096, '\0');
    const ssize_t length = readlink("/proc/self/exe", path.data(), path.size());
    if (length <= 0 || static_cast<std::size_t>(length) >= path.size()) return std::string();
    path.resize(static_cast<std::size_t>(length));
    return path.substr(0, path.rfind('/'));
}

bool isFile(const std::string& path) {
    struct stat s {};
    return stat(path.c_str(), &s) == 0 && S_ISREG(s.st_mode);
}

// FOLDER/RELATIVE with the leading "../" of RELATIVE taken off FOLDER, so
// that an error names the file plainly.
std::string under(std::string folder, std::string relative) {
    while (relative.rfind("../", 0) == 0 && folder.size() > 1) {
        folder.erase(folder.rfind('/'));
        if (folder.empty()) folder = "/";
        relative.erase(0, 3);
    }
    return folder + (folder == "/" ? "" : "/") + relative;
}

// Installed: <bin>/FGC_MPI_MODULE_FROM_BINDIR; in the build tree: beside the program.
std::vector<std::string> moduleCandidates() {
    const std::string folder = programFolder();
    if (folder.empty()) return {};
    return {under(folder, FGC_MPI_MODULE_FROM_BINDIR), folder + "/" FGC_MPI_MODULE_NAME};
}
#endif

}  // namespace

MpiLaunch mpiLaunchFromEnvironment() {
    MpiLaunch launch;
    int size = environmentNumber("OMPI_COMM_WORLD_SIZE");
    if (size < 0) size = environmentNumber("PMI_SIZE");
    int rank = environmentNumber("OMPI_COMM_WORLD_RANK");
    if (rank < 0) rank = environmentNumber("PMIX_RANK");
    if (rank < 0) rank = environmentNumber("PMI_RANK");
    launch.byMpirun = size >= 0 || rank >= 0 || std::getenv("PMIX_RANK") != nullptr || std::getenv("PMI_RANK") != nullptr;
    if (size >= 1) launch.size = size;
    if (rank >= 0) launch.rank = rank;
    // PMIx alone does not give the size; a rank beyond 0 says there are several.
    if (launch.rank >= launch.size) launch.size = launch.rank + 1;
    return launch;
}

bool mpiBuiltIn() {
#ifdef FGC_HAVE_MPI_MODULE
    return true;
#else
    return false;
#endif
}

MpiSession::MpiSession(int& argc, char**& argv) {
#ifdef FGC_HAVE_MPI_MODULE
    if (!mpiLaunchFromEnvironment().byMpirun) return;
    std::string tried;
    for (const std::string& file : moduleCandidates()) {
        if (!isFile(file)) {
            tried += (tried.empty() ? "" : ", ") + file;
            continue;
        }
        // Global: OpenMPI's own components, which it loads later, look up
        // libmpi's symbols in the process.
        void* module = dlopen(file.c_str(), RTLD_NOW | RTLD_GLOBAL);
        if (!module) {
            const char* why = dlerror();
            sessionProblem = "the MPI module cannot be loaded: " + std::string(why ? why : file);
            return;
        }
        auto start = reinterpret_cast<MpiWorld* (*)(int*, char***)>(dlsym(module, FGC_MPI_MODULE_START));
        finish_ = reinterpret_cast<void (*)(MpiWorld*)>(dlsym(module, FGC_MPI_MODULE_FINISH));
        if (!start || !finish_) {
            finish_ = nullptr;
            sessionProblem = "the MPI module " + file + " is not this program's (it lacks " FGC_MPI_MODULE_START ")";
            return;
        }
        // The module stays loaded until the process ends: MPI is not made to be unloaded.
        world_ = start(&argc, &argv);
        sessionWorld = world_;
        return;
    }
    sessionProblem = "its MPI module is missing (looked for " + (tried.empty() ? std::string(FGC_MPI_MODULE_NAME) : tried) + ")";
#else
    (void)argc;
    (void)argv;
#endif
}

MpiSession::~MpiSession() {
    if (!world_) return;
    sessionWorld = nullptr;
    finish_(world_);
}

MpiWorld& processWorld() {
    static SingleProcessWorld single;
    return sessionWorld ? *sessionWorld : single;
}

std::string whyNoMpiWorld() {
    if (!mpiBuiltIn())
        return "this fgcontrol-cli was built without MPI (install libopenmpi-dev and rebuild, or run shards with "
               "--shard I/N and `fgcontrol-cli merge`)";
    if (!sessionProblem.empty()) return sessionProblem;
    if (sessionWorld) return "its MPI library sees a single process (was it started by another MPI's launcher?)";
    return "MPI is not initialised in this program";
}

}  // namespace Cli
