#pragma once

#include <QObject>
#include <QString>

#include <map>
#include <utility>
#include <vector>

// The latest inference results of each factor graph, keyed by object ids so
// that a result never points at a deleted node. Inference runs on a copy of
// the graph on a worker thread (InferenceRunner); its results land here and
// every message display and belief view reads them from here.
class InferenceResults : public QObject {
    Q_OBJECT
public:
    enum class Direction { FactorToVariable, VariableToFactor };

    struct GraphResult {
        std::map<qint64, std::vector<double>> marginals;  // by variable id
        std::map<std::pair<qint64, qint64>, std::vector<double>> factorToVariable;  // (factor, variable)
        std::map<std::pair<qint64, qint64>, std::vector<double>> variableToFactor;  // (factor, variable)
        bool converged = false;
        bool exact = false;  // exact by construction: one pass (junction tree, BP on a forest)
        int iterations = 0;
        double maxDiff = 0.0;  // the largest belief change of the last sweep
        double logZ = 0.0;
        QString method;
        // After a run that did not converge: the junction tree's table
        // entries when exact inference is cheap for this graph, else 0.
        double exactTableEntries = 0.0;
    };

    explicit InferenceResults(QObject* parent = nullptr) : QObject(parent) {}

    void store(qint64 graphId, GraphResult result);
    void clear(qint64 graphId);
    void clearAll();

    bool hasResult(qint64 graphId) const { return results_.count(graphId) > 0; }
    const GraphResult* result(qint64 graphId) const;
    // Empty when there is no result for it.
    std::vector<double> marginal(qint64 graphId, qint64 variableId) const;
    std::vector<double> message(qint64 graphId, qint64 factorId, qint64 variableId, Direction direction) const;
    // How often results arrived (for tests and the status bar).
    int generation() const { return generation_; }

signals:
    void updated(qint64 graphId);

private:
    std::map<qint64, GraphResult> results_;
    int generation_ = 0;
};
