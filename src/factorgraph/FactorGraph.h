#pragma once

#include "factorgraph/engine/BeliefPropagation.h"
#include "factorgraph/engine/CompiledGraph.h"
#include "factorgraph/engine/DiscreteModel.h"
#include "framework/FWConnectorClass.h"

#include <QPointF>

#include <map>
#include <memory>
#include <vector>

class FactorNode;
class VariableNode;

// A factor graph of any topology (§2.2.1): its children are its nodes. It is
// the editable representation; inference runs on a compiled copy
// (CompiledGraph) that is rebuilt on demand after a structural edit and
// updated in place after a table edit.
class FactorGraph : public FWConnectorClass {
public:
    enum class Method { BeliefPropagation, MaxProduct, Exact };
    enum class Schedule { Sequential, Parallel };

    explicit FactorGraph(const QString& name = QString(), FWSerializable* parent = nullptr);
    ~FactorGraph() override;

    QString getType() const override { return QStringLiteral("FactorGraph"); }
    void serializeParameters(FWParameterSynchronizationInterface& archive) override;
    // Not inside a node of another graph.
    bool acceptsParent(const FWSerializable& parent) const override;

    /// @name Nodes
    /// @{
    std::vector<VariableNode*> variables() const;
    std::vector<FactorNode*> factors() const;
    VariableNode* addVariable(const QString& name, int states, QPointF position = QPointF());
    FactorNode* addFactor(const QString& name, const std::vector<VariableNode*>& variables,
                          QPointF position = QPointF());
    VariableNode* variableByName(const QString& name) const;
    /// @}

    /// @name Conversion to and from the engine's plain model
    /// @{
    // Variables in the graph's order (children order), labels = names.
    DiscreteModel toDiscreteModel() const;
    // Appends the model's variables and factors as nodes (laid out on a grid).
    void appendModel(const DiscreteModel& model);
    // Per variable, in variables() order: VariableNode::evidence().
    Evidence collectEvidence() const;
    /// @}

    /// @name Inference settings (parameters) and results
    /// @{
    Method method() const { return method_; }
    void setMethod(Method m) { method_ = m; }
    BPOptions bpOptions() const;
    void setBpOptions(const BPOptions& options);
    // The largest junction tree exact inference may build, in table entries;
    // 0: JunctionTree::defaultMaxTableEntries() (half the machine's memory).
    qint64 maxExactEntries() const { return maxExactEntries_; }

    // Runs the configured method with the current evidence, keeps the
    // result and the final messages, and notifies observers. Throws FWError.
    const BPResult& runInference();
    bool hasResult() const { return hasResult_; }
    const BPResult& lastResult() const { return result_; }
    // Empty when there is no current result for the node.
    std::vector<double> marginal(const VariableNode* v) const;
    std::vector<double> factorBelief(const FactorNode* f) const;
    // Messages of the last BP run (empty for exact inference or without a run).
    std::vector<double> factorToVariableMessage(const FactorNode* f, const VariableNode* v) const;
    std::vector<double> variableToFactorMessage(const VariableNode* v, const FactorNode* f) const;
    /// @}

    // The compiled form, rebuilt if a structural edit made it stale.
    const CompiledGraph& compiled();
    int indexOf(const VariableNode* v) const;  // in the compiled form, -1 if unknown
    int indexOf(const FactorNode* f) const;

    // Called by nodes: connections, state counts or CPD flags changed.
    void structureChanged();
    // Called by a factor after a table edit: updates the compiled copy only.
    void factorTableChanged(FactorNode* f);

protected:
    void childrenChanged() override { structureChanged(); }

private:
    Method method_ = Method::BeliefPropagation;
    Schedule schedule_ = Schedule::Sequential;
    double damping_ = 0.0;
    double tolerance_ = 1e-9;
    int maxIterations_ = 10000;
    int threads_ = 1;
    qint64 maxExactEntries_ = 0;

    std::unique_ptr<CompiledGraph> compiled_;
    std::unique_ptr<BeliefPropagation> bp_;
    std::map<const VariableNode*, int> variableIndex_;
    std::map<const FactorNode*, int> factorIndex_;
    BPResult result_;
    bool hasResult_ = false;
};
