#pragma once

#include "gui/jobs/InferenceResults.h"

#include <QFutureWatcher>
#include <QObject>

#include <atomic>
#include <memory>

class EditorContext;
class FactorGraph;

// Runs inference for a factor graph on a worker thread so that a large
// graph never freezes the window. The graph is copied on the GUI thread
// (its plain DiscreteModel, evidence and settings), the copy is solved on
// the worker, and the results are stored in InferenceResults back on the
// GUI thread. Meanwhile the graph is marked busy in the EditorContext, so
// structural edits of it are refused. BP reports each sweep
// (BPOptions::onSweep): the runner passes that on as progress (at most
// every 100 ms) and, after Cancel, tells the engine to stop at the end of
// the sweep; the stopped run's result is discarded. The junction tree
// polls the same flag between cliques.
class InferenceRunner : public QObject {
    Q_OBJECT
public:
    explicit InferenceRunner(EditorContext* context, QObject* parent = nullptr);
    ~InferenceRunner() override;

    // Returns false (with a status message) when a run is already going.
    bool start(FactorGraph* graph);
    bool isRunning() const { return graphId_ != 0; }
    void cancel();
    // Blocks until the worker of the last run has finished and its result
    // (unless cancelled) has been delivered (tests, --screenshot).
    void waitForFinished();

signals:
    void started(const QString& graphName);
    // BP only: sweeps done so far and the largest belief change of the last.
    void progress(int iterations, double maxDiff);
    // ok=false: message says why (an FWError from the engine, or cancelled).
    void finished(bool ok, const QString& message);

private:
    struct Outcome {
        InferenceResults::GraphResult result;
        QString error;
    };
    void deliver();

    EditorContext* context_;
    QFutureWatcher<Outcome> watcher_;
    qint64 graphId_ = 0;
    bool cancelled_ = false;
    unsigned runSerial_ = 0;  // progress of an earlier run is ignored
    // Read by the worker after every sweep; set by cancel().
    std::shared_ptr<std::atomic<bool>> stopRequested_;
};
