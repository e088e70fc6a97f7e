#pragma once

#include <QFutureWatcher>
#include <QObject>
#include <QString>

#include <atomic>
#include <functional>
#include <memory>
#include <vector>

class EditorContext;
class FWError;
class FWRoot;
class FWSerializable;

// Runs the editor's long tasks (inference, training, experiments, and the
// HNN and Katana runs to come) on a worker thread, one step at a time, so
// the window never freezes. What every such task needs is here once:
//
//  - busy marks: the objects a job uses are marked in the EditorContext
//    while it runs (only those no other job has marked), so edits, undo and
//    redo of them are refused; they are released however the job ends;
//  - steps: `step` runs on the worker and never touches a model object the
//    GUI thread sees (it works on a copy: copySetup, or plain data); it
//    returns a delivery that runs on the GUI thread, where results are
//    copied back; `another` then decides whether a further step follows
//    (training rounds);
//  - progress: the worker may call reportProgress at any rate; the view
//    gets at most ten signals a second (a job may ask for more, such as
//    the ~30 a second of a live drawing);
//  - cancel: sets the flag the step polls; with Cancel::DropResult the job
//    ends at once (marks released, the late result dropped), with
//    Cancel::FinishStep the running step finishes and is delivered;
//  - errors: an FWError (or other exception) from a step ends the job with
//    ok = false and the message.
//
// One runner runs one job at a time; each view that starts jobs owns one.
class JobRunner : public QObject {
    Q_OBJECT
public:
    using Delivery = std::function<void()>;
    using Step = std::function<Delivery(const std::atomic<bool>& cancel)>;
    enum class Cancel { DropResult, FinishStep };

    struct Job {
        QString title;               // for status messages ("Training 'trainer'")
        std::vector<qint64> busy;    // ids marked busy while the job runs
        Step step;                   // on the worker
        std::function<bool()> another;  // on the GUI thread after a delivery; empty: one step
        Cancel cancel = Cancel::DropResult;
        int progressIntervalMs = 100;  // the least time between two progress signals
    };

    // Without a context (views made outside an editor) nothing is marked busy.
    explicit JobRunner(EditorContext* context, QObject* parent = nullptr);
    ~JobRunner() override;

    // False (and a status message) when a job is running already.
    bool start(Job job);
    bool isRunning() const { return running_; }
    void cancel();
    bool cancelRequested() const { return cancel_->load(std::memory_order_relaxed); }
    // Blocks until the running step is done and delivered (tests, --screenshot).
    void waitForStep();
    // Processes events until the job has ended or timeoutMs passed.
    bool waitUntilIdle(int timeoutMs);

    // Thread-safe: progress of the running step (done so far, a value such
    // as the last belief change), throttled to the job's progressIntervalMs
    // (10 Hz by default).
    void reportProgress(int done, double value);

    // A copy of the setup that `member` belongs to, ids kept, with its bulk
    // data: what a worker may use. Throws FWError.
    static std::shared_ptr<FWRoot> copySetup(FWSerializable* member, const QString& label);

signals:
    void started(const QString& title);
    void progress(int done, double value);
    // ok = false: message says why (an error, or cancelled).
    void finished(bool ok, const QString& message);

private:
    void runStep();
    void stepEnded();
    void end(bool ok, const QString& message);

    struct Outcome {
        Delivery delivery;
        QString error;
        // An FWError, worded on the GUI thread (EditorContext::errorText).
        std::shared_ptr<FWError> failure;
    };

    EditorContext* context_;
    Job job_;
    QFutureWatcher<Outcome> watcher_;
    std::shared_ptr<std::atomic<bool>> cancel_;
    std::vector<qint64> marked_;  // what this job marked busy
    bool running_ = false;
    std::atomic<unsigned> serial_{0};  // progress of an earlier job is ignored (read by workers)
    std::shared_ptr<std::atomic<long long>> lastProgressMs_;
    std::atomic<int> progressIntervalMs_{100};
};
