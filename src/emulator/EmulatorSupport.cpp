#include "emulator/EmulatorSupport.h"

#include <fcntl.h>
#include <signal.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>

namespace EmulatorSupport {

namespace {
volatile sig_atomic_t endRequested = 0;

void requestTermination(int) { endRequested = 1; }

bool parseLong(const char* text, long minimum, long& out) {
    char* end = nullptr;
    errno = 0;
    const long value = std::strtol(text, &end, 10);
    if (errno != 0 || end == text || *end != '\0' || value < minimum) return false;
    out = value;
    return true;
}
}  // namespace

void installTerminationHandlers() {
    struct sigaction action{};
    action.sa_handler = requestTermination;
    sigemptyset(&action.sa_mask);
    ::sigaction(SIGTERM, &action, nullptr);
    ::sigaction(SIGINT, &action, nullptr);
    ::signal(SIGPIPE, SIG_IGN);
}

bool terminationRequested() { return endRequested != 0; }

timespec now() {
    timespec t{};
    ::clock_gettime(CLOCK_MONOTONIC, &t);
    return t;
}

timespec addNanoseconds(timespec t, long nanoseconds) {
    t.tv_nsec += nanoseconds;
    while (t.tv_nsec >= 1000000000L) {
        t.tv_nsec -= 1000000000L;
        ++t.tv_sec;
    }
    return t;
}

long millisecondsBetween(const timespec& from, const timespec& to) {
    return (to.tv_sec - from.tv_sec) * 1000L + (to.tv_nsec - from.tv_nsec) / 1000000L;
}

bool sleepUntil(const timespec& due) {
    while (::clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &due, nullptr) == EINTR)
        if (terminationRequested()) return false;
    return !terminationRequested();
}

PseudoTerminal::~PseudoTerminal() {
    if (!linkPath_.empty()) ::unlink(linkPath_.c_str());
    if (slaveHolder_ >= 0) ::close(slaveHolder_);
    if (master_ >= 0) ::close(master_);
}

bool PseudoTerminal::open(const std::string& linkPath, std::string& error) {
    master_ = ::posix_openpt(O_RDWR | O_NOCTTY);
    if (master_ < 0 || ::grantpt(master_) != 0 || ::unlockpt(master_) != 0) {
        error = std::string("cannot create a pseudo-terminal: ") + std::strerror(errno);
        return false;
    }
    const int flags = ::fcntl(master_, F_GETFL);
    if (flags < 0 || ::fcntl(master_, F_SETFL, flags | O_NONBLOCK) != 0) {
        error = std::string("cannot make the pseudo-terminal non-blocking: ") + std::strerror(errno);
        return false;
    }
    const char* slaveName = ::ptsname(master_);
    if (!slaveName) {
        error = std::string("ptsname failed: ") + std::strerror(errno);
        return false;
    }
    slavePath_ = slaveName;
    slaveHolder_ = ::open(slavePath_.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK);
    if (slaveHolder_ >= 0) {
        termios raw{};
        if (::tcgetattr(slaveHolder_, &raw) == 0) {
            ::cfmakeraw(&raw);
            ::tcsetattr(slaveHolder_, TCSANOW, &raw);
        }
    }
    if (!linkPath.empty()) {
        struct stat existing{};
        if (::lstat(linkPath.c_str(), &existing) == 0 && S_ISLNK(existing.st_mode)) ::unlink(linkPath.c_str());
        if (::symlink(slavePath_.c_str(), linkPath.c_str()) != 0) {
            error = "cannot create link " + linkPath + ": " + std::strerror(errno);
            return false;
        }
        linkPath_ = linkPath;
    }
    return true;
}

OptionSetter textOption(std::string& field) {
    return [&field](const char* value) {
        field = value;
        return true;
    };
}

OptionSetter numberOption(long& field, long minimum) {
    return [&field, minimum](const char* value) { return parseLong(value, minimum, field); };
}

OptionSetter numberOption(std::uint64_t& field) {
    return [&field](const char* value) {
        long parsed = 0;
        if (!parseLong(value, 0, parsed)) return false;
        field = static_cast<std::uint64_t>(parsed);
        return true;
    };
}

OptionSetter numberOption(double& field) {
    return [&field](const char* text) {
        char* end = nullptr;
        errno = 0;
        const double value = std::strtod(text, &end);
        if (errno != 0 || end == text || *end != '\0') return false;
        field = value;
        return true;
    };
}

bool parseOptions(int argc, char** argv, const std::vector<std::pair<std::string, OptionSetter>>& options,
                  const std::string& usage, std::string& message, bool& helpRequested) {
    helpRequested = false;
    for (int i = 1; i < argc; ++i) {
        const std::string option = argv[i];
        if (option == "--help" || option == "-h") {
            helpRequested = true;
            message = usage;
            return false;
        }
        if (i + 1 >= argc) {
            message = "option " + option + " needs a value (or is unknown)\n" + usage;
            return false;
        }
        const char* value = argv[++i];
        const OptionSetter* setter = nullptr;
        for (const auto& known : options)
            if (known.first == option) setter = &known.second;
        if (!setter) {
            message = "unknown option " + option + "\n" + usage;
            return false;
        }
        if (!(*setter)(value)) {
            message = "option " + option + ": '" + value + "' is not a valid number\n";
            return false;
        }
    }
    return true;
}

}  // namespace EmulatorSupport
