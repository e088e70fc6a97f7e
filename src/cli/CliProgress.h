#pragma once

#include <atomic>
#include <functional>
#include <iosfwd>
#include <string>

// Progress and Ctrl-C for the long commands of fgcontrol-cli (train,
// explore), one piece for both.
namespace Cli {

// While one exists, SIGINT does not end the process but sets stopRequested(),
// which the command watches (GraphTrainer's cancel flag, the check between
// batches of points); the previous handler comes back when it goes. Only
// one at a time.
class InterruptScope {
public:
    InterruptScope();
    ~InterruptScope();
    InterruptScope(const InterruptScope&) = delete;
    InterruptScope& operator=(const InterruptScope&) = delete;

    static const std::atomic<bool>& flag();
    static bool stopRequested() { return flag().load(); }
};

// Progress of `total` units ("rounds", "points") on `err`: on a terminal a
// bar redrawn in place, otherwise a plain line at every tenth of the way.
class ProgressReport {
public:
    // `terminal`: whether `err` is a terminal (see isTerminal).
    ProgressReport(std::ostream& err, std::string what, int total, bool terminal);
    ~ProgressReport() { finish(); }  // an error line after the bar starts on a line of its own
    ProgressReport(const ProgressReport&) = delete;
    ProgressReport& operator=(const ProgressReport&) = delete;
    // `done` units of total; `detail` is appended ("log-likelihood -12.5").
    void update(int done, const std::string& detail = std::string());
    // Ends the bar's line on a terminal.
    void finish();

    // Whether `stream` is this process's stderr and that is a terminal.
    static bool isTerminal(const std::ostream& stream);

    // Tests: called after every update with (done, total), e.g. to raise
    // SIGINT part-way through. Empty: nothing.
    using Observer = std::function<void(int done, int total)>;
    static void setObserverForTests(Observer observer);

private:
    std::ostream& err_;
    std::string what_;
    int total_;
    bool terminal_;
    int lastTenth_ = 0;
    bool drawn_ = false;
};

}  // namespace Cli
