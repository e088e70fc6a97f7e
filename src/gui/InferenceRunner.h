#pragma once

#include "gui/InferenceResults.h"

#include <QFutureWatcher>
#include <QObject>

class EditorContext;
class FactorGraph;

// Runs inference for a factor graph on a worker thread so that a large
// graph never freezes the window. The graph is copied on the GUI thread
// (its plain DiscreteModel, evidence and settings), the copy is solved on
// the worker, and the results are stored in InferenceResults back on the
// GUI thread. Meanwhile the graph is marked busy in the EditorContext, so
// structural edits of it are refused. Cancel discards the result when it
// arrives: the engine has no safe point to stop at mid-sweep.
class InferenceRunner : public QObject {
    Q_OBJECT
public:
    explicit InferenceRunner(EditorContext* context, QObject* parent = nullptr);
    ~InferenceRunner() override;

    // Returns false (with a status message) when a run is already going.
    bool start(FactorGraph* graph);
    bool isRunning() const { return graphId_ != 0; }
    void cancel();
    // Blocks until the current run has been delivered (tests, --screenshot).
    void waitForFinished();

signals:
    void started(const QString& graphName);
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
};
