#pragma once

#include "factorgraph/engine/BeliefPropagation.h"
#include "framework/ExtendedConnectorClass.h"
#include "framework/FWError.h"
#include "trainers/FactorBelief.h"

#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

class AbstractTrainer;
class DataModel;
class FactorGraph;
class VariableNode;

// The graph training module of §2.3.2 (Fig. 2.5): trains the factor nodes
// of a FactorGraph on the data points of a DataModel, through its children,
// the factor node trainers (any AbstractTrainer subclass, created by the
// factory).
//
// One training round:
//  1. BP without evidence gives p(X_a) of every trained factor and log Z —
//     once per round (per update), not once per data point;
//  2. for each data point i of the range: DataModel::selectDataPoint(i),
//     every observed VariableNode takes its evidence from its linked
//     DataVariable (VariableNode::evidence()), unobserved nodes are free;
//     BP runs to convergence (the exact leaf-root-leaf pass on trees) on ONE
//     BeliefPropagation over the graph's compiled form, and every
//     participating trainer is told the belief p(X_a | Y^i) of its factor.
//     Points with the same one-hot evidence share one run: each distinct
//     pattern runs once and the trainers get its number of points
//     (setFastPaths);
//  3. the participating trainers update (endBatch). These are all enabled
//     non-batch trainers and ONE enabled batch trainer (EM), the batch
//     trainers taking turns round by round ("M-step on one factor per
//     update in turn", §3.3.2: eq. 3.5 assumes small changes of Z).
//
// The round's log-likelihood of the training data is
//   LL = sum_i log p(Y^i) = sum_i (log Z(Y^i) - log Z),
// with the parameters the round started with (it comes out of the same BP
// runs, at no extra cost): exact on trees, the Bethe approximation on loopy
// graphs. With soft evidence p(Y^i) is the likelihood of the evidence
// vectors, sum_X p(X) prod_v e_v(X_v).
//
// BP settings (schedule, damping, tolerance, iterations, threads) are the
// graph's own; training always uses sum-product (a max-product graph setting
// is overridden).
class GraphTrainer : public ExtendedConnectorClass {
public:
    struct RoundReport {
        double logLikelihood = 0.0;  // sum_i log p(Y^i) before this round's update
        int points = 0;              // data points presented
        double seconds = 0.0;        // wall-clock time of the round
        bool completed = true;       // false: cancelled, nothing was updated
        bool exact = true;           // every BP run was exact (a forest)
    };
    // Called after each completed round: its report, the round number
    // (1-based) and the number of rounds asked for.
    using Progress = std::function<void(const RoundReport& report, int round, int rounds)>;

    explicit GraphTrainer(const QString& name = QString(), FWSerializable* parent = nullptr);
    ~GraphTrainer() override;

    QString getType() const override { return QStringLiteral("GraphTrainer"); }
    void serializeParameters(FWParameterSynchronizationInterface& archive) override;

    /// @name Links and parameters
    /// @{
    FactorGraph* graph() const { return graph_; }
    void setGraph(FactorGraph* graph);
    DataModel* dataModel() const { return dataModel_; }
    void setDataModel(DataModel* model);
    // The range of data points, inclusive; -1 = from the first / to the last.
    int firstDataPoint() const { return firstDataPoint_; }
    int lastDataPoint() const { return lastDataPoint_; }
    void setDataPointRange(int first, int last);
    // Rounds that train() does when it is not told a number (the dock's "N steps").
    int rounds() const { return rounds_; }
    void setRounds(int rounds);
    /// @}

    // On (the default): data points with the same one-hot evidence share one
    // clamped run, counted with their number; single-state data variables
    // are read from the trace directly; BP computes the messages into
    // observed leaves at their evidence only (see runBatch). Off: every
    // point runs on its own through VariableNode::evidence() with libDAI's
    // full messages — the pass the fast one is tested against, and the old
    // cost for benchmarks. Not saved.
    bool fastPaths() const { return fastPaths_; }
    void setFastPaths(bool on) { fastPaths_ = on; }

    // The trainers (children), in order.
    std::vector<AbstractTrainer*> trainers() const;

    // Checks the configuration without training; throws FWError with a
    // clear message (see trainRound).
    void validate() const;

    // One round (see the class comment). Throws FWError when there is no
    // graph or data model, the data model has no data points in the range,
    // an enabled trainer has no factor or its factor is connected to no
    // observed variable ("...; nothing to learn"), an observed variable node
    // is not linked to a data variable of the model, or encoding a data point
    // fails (message names the data point and the variable node). A cancel
    // flag set during the round stops it before any update (completed =
    // false).
    RoundReport trainRound(const std::atomic<bool>* cancel = nullptr);
    // `rounds` rounds (<= 0: rounds()); stops early when *cancel becomes true.
    std::vector<RoundReport> train(int rounds, const Progress& progress = {},
                                   const std::atomic<bool>* cancel = nullptr);
    // sum_i log p(Y^i) of the current parameters, without training.
    double logLikelihood();

    /// @name Results (saved, read-only in the properties window)
    /// @{
    int stepsDone() const { return stepsDone_; }
    // The log-likelihood of each completed round, oldest first.
    const std::vector<double>& logLikelihoodHistory() const { return history_; }
    void clearHistory();
    /// @}

private:
    struct Participant;
    struct Observed;
    struct Plan;

    Plan makePlan(bool forTraining) const;
    RoundReport runBatch(const Plan& plan, bool update, const std::atomic<bool>* cancel);
    FWError::Location here(const char* parameter = "") const;

    FactorGraph* graph_ = nullptr;
    DataModel* dataModel_ = nullptr;
    int firstDataPoint_ = -1;
    int lastDataPoint_ = -1;
    int rounds_ = 10;
    int stepsDone_ = 0;
    int nextBatchTrainer_ = 0;  // whose turn it is among the enabled batch trainers
    std::vector<double> history_;
    bool fastPaths_ = true;

    // Per trained factor, reused from round to round (no per-point allocation).
    std::vector<FactorBelief> beliefs_;
    std::vector<std::vector<double>> unclampedBeliefs_;
    // The one-hot evidence patterns of a round: key (state and value per
    // observed node) -> group; per group its first data point, its number of
    // points, and per observed node the state and value.
    std::unordered_map<std::string, int> groupIndex_;
    std::vector<int> groupFirstPoint_;
    std::vector<int> groupPoints_;
    std::vector<int> groupStates_;
    std::vector<double> groupValues_;
};
