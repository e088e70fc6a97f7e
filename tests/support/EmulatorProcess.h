#pragma once

// A device emulator (fgcontrol-pendulum-emulator, fgcontrol-katana-emulator)
// as a child process of a test, without Qt (the
// control and CLI suites have no QCoreApplication): started with
// posix_spawn, its first line on stdout is the device path; it gets SIGTERM
// when the object goes (and SIGKILL if it does not end). A test can also
// freeze it at a moment of its choosing (SIGSTOP: the device stalls) or end
// it (the device vanishes).
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <cerrno>
#include <string>
#include <vector>

extern char** environ;

class EmulatorProcess {
public:
    EmulatorProcess(const std::string& program, const std::vector<std::string>& arguments) {
        int out[2];
        if (::pipe(out) != 0) return;
        posix_spawn_file_actions_t actions;
        posix_spawn_file_actions_init(&actions);
        posix_spawn_file_actions_adddup2(&actions, out[1], STDOUT_FILENO);
        posix_spawn_file_actions_addclose(&actions, out[0]);
        posix_spawn_file_actions_addclose(&actions, out[1]);
        std::vector<std::string> words{program};
        words.insert(words.end(), arguments.begin(), arguments.end());
        std::vector<char*> argv;
        for (std::string& w : words) argv.push_back(w.data());
        argv.push_back(nullptr);
        if (::posix_spawn(&pid_, program.c_str(), &actions, nullptr, argv.data(), environ) != 0) pid_ = -1;
        posix_spawn_file_actions_destroy(&actions);
        ::close(out[1]);
        stdout_ = out[0];
        if (pid_ < 0) return;
        // The device path, one line; a generous limit for a loaded machine.
        std::string line;
        const long deadline = nowMilliseconds() + 10000;
        while (nowMilliseconds() < deadline) {
            pollfd request{stdout_, POLLIN, 0};
            if (::poll(&request, 1, 100) <= 0) continue;
            char c = 0;
            const ssize_t got = ::read(stdout_, &c, 1);
            if (got <= 0) break;
            if (c == '\n') {
                device_ = line;
                break;
            }
            line += c;
        }
    }
    ~EmulatorProcess() {
        if (pid_ > 0 && !ended_) {
            ::kill(pid_, SIGTERM);
            ::kill(pid_, SIGCONT);  // a frozen one must run to end
            if (!waitForExit(5000)) {
                ::kill(pid_, SIGKILL);
                int status = 0;
                ::waitpid(pid_, &status, 0);
            }
        }
        if (stdout_ >= 0) ::close(stdout_);
    }
    EmulatorProcess(const EmulatorProcess&) = delete;
    EmulatorProcess& operator=(const EmulatorProcess&) = delete;

    // The slave side of its pseudo-terminal; empty when it did not start.
    const std::string& device() const { return device_; }

    // The device stops sending (the process is frozen) / sends again.
    void freeze() {
        if (pid_ > 0 && !ended_) ::kill(pid_, SIGSTOP);
    }
    void thaw() {
        if (pid_ > 0 && !ended_) ::kill(pid_, SIGCONT);
    }
    // Ends the emulator now: the device disappears. Returns once it ended.
    bool end() {
        if (pid_ <= 0 || ended_) return ended_;
        ::kill(pid_, SIGTERM);
        ::kill(pid_, SIGCONT);
        return waitForExit(10000);
    }

    // Waits up to `milliseconds` for the emulator to end; true when it has.
    bool waitForExit(long milliseconds) {
        if (pid_ <= 0 || ended_) return ended_;
        const long deadline = nowMilliseconds() + milliseconds;
        for (;;) {
            int status = 0;
            const pid_t done = ::waitpid(pid_, &status, WNOHANG);
            if (done == pid_ || (done < 0 && errno != EINTR)) {
                if (done == pid_) status_ = status;
                ended_ = true;
                return true;
            }
            if (nowMilliseconds() >= deadline) return false;
            ::usleep(10000);
        }
    }

    // Once it ended (end() or waitForExit() returned true): whether it
    // exited by itself rather than by a signal, and its exit code (-1 when
    // it did not exit normally).
    bool exitedNormally() const { return ended_ && status_ >= 0 && WIFEXITED(status_); }
    int exitCode() const { return exitedNormally() ? WEXITSTATUS(status_) : -1; }

private:
    static long nowMilliseconds() {
        timespec t{};
        ::clock_gettime(CLOCK_MONOTONIC, &t);
        return static_cast<long>(t.tv_sec) * 1000L + t.tv_nsec / 1000000L;
    }

    pid_t pid_ = -1;
    int stdout_ = -1;
    bool ended_ = false;
    int status_ = -1;  // waitpid's status once it ended
    std::string device_;
};

// Emulator::parseArguments over a command line given as words (the program
// first), as the tests of an emulator's options call it.
template <class Emulator>
bool parseEmulatorArguments(std::vector<std::string> words, typename Emulator::Options& options, std::string& message,
                            bool& help) {
    std::vector<char*> argv;
    for (std::string& w : words) argv.push_back(w.data());
    argv.push_back(nullptr);
    return Emulator::parseArguments(static_cast<int>(words.size()), argv.data(), options, message, help);
}
