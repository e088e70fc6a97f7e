#include "cli/CliProgress.h"

#include <csignal>
#include <cstdio>
#include <iostream>
#include <ostream>
#include <utility>

#include <unistd.h>

namespace Cli {

namespace {
std::atomic<bool> stopFlag{false};
static_assert(std::atomic<bool>::is_always_lock_free, "set from a signal handler");

extern "C" void requestStop(int) { stopFlag.store(true); }

struct sigaction previousAction;

ProgressReport::Observer& observer() {
    static ProgressReport::Observer o;
    return o;
}
}  // namespace

InterruptScope::InterruptScope() {
    stopFlag.store(false);
    struct sigaction action = {};
    action.sa_handler = requestStop;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESTART;
    sigaction(SIGINT, &action, &previousAction);
}

InterruptScope::~InterruptScope() { sigaction(SIGINT, &previousAction, nullptr); }

const std::atomic<bool>& InterruptScope::flag() { return stopFlag; }

ProgressReport::ProgressReport(std::ostream& err, std::string what, int total, bool terminal)
    : err_(err), what_(std::move(what)), total_(total > 0 ? total : 1), terminal_(terminal) {}

void ProgressReport::update(int done, const std::string& detail) {
    const int tenth = static_cast<int>(10LL * done / total_);
    const std::string counts = std::to_string(done) + "/" + std::to_string(total_) + " " + what_;
    if (terminal_) {
        constexpr int width = 30;
        const int filled = static_cast<int>(static_cast<long long>(width) * done / total_);
        err_ << "\r[" << std::string(static_cast<std::size_t>(filled), '#')
             << std::string(static_cast<std::size_t>(width - filled), '.') << "] " << counts;
        if (!detail.empty()) err_ << "  " << detail;
        err_ << "\033[K" << std::flush;
        drawn_ = true;
    } else if (tenth != lastTenth_ || done == total_) {
        err_ << "  " << counts << " (" << 100LL * done / total_ << " %)";
        if (!detail.empty()) err_ << "  " << detail;
        err_ << "\n" << std::flush;
    }
    lastTenth_ = tenth;
    if (observer()) observer()(done, total_);
}

void ProgressReport::finish() {
    if (terminal_ && drawn_) err_ << "\n" << std::flush;
    drawn_ = false;
}

bool ProgressReport::isTerminal(const std::ostream& stream) {
    return &stream == &std::cerr && isatty(STDERR_FILENO) == 1;
}

void ProgressReport::setObserverForTests(Observer o) { observer() = std::move(o); }

}  // namespace Cli
