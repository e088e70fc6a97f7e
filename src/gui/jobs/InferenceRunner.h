#pragma once

#include "gui/jobs/InferenceResults.h"
#include "gui/jobs/JobRunner.h"

#include <QObject>

class EditorContext;
class FactorGraph;

// Inference for a factor graph as a job (JobRunner): the graph is copied on
// the GUI thread (its plain DiscreteModel, evidence and settings), the copy
// is solved on the worker through the inference registry, and the results
// are stored in InferenceResults back on the GUI thread. Meanwhile the
// graph is busy. Iterative methods report each sweep as progress; Cancel
// stops them at the end of the sweep (the junction tree after its current
// clique) and the result is dropped.
class InferenceRunner : public QObject {
    Q_OBJECT
public:
    explicit InferenceRunner(EditorContext* context, QObject* parent = nullptr);

    // Returns false (with a status message) when a run is already going.
    bool start(FactorGraph* graph);
    bool isRunning() const { return jobs_.isRunning(); }
    void cancel() { jobs_.cancel(); }
    // Blocks until the worker of the last run has finished and its result
    // (unless cancelled) has been delivered (tests, --screenshot).
    void waitForFinished() { jobs_.waitForStep(); }

signals:
    void started(const QString& graphName);
    // Iterative methods: sweeps done so far and the largest belief change of the last.
    void progress(int iterations, double maxDiff);
    // ok=false: message says why (an FWError from the engine, or cancelled).
    void finished(bool ok, const QString& message);

private:
    EditorContext* context_;
    JobRunner jobs_;
    QString graphName_;
    QString summary_;
};
