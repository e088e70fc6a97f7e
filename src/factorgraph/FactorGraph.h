#pragma once

#include "factorgraph/engine/CompiledGraph.h"
#include "factorgraph/engine/DiscreteModel.h"
#include "factorgraph/engine/InferenceAlgorithm.h"
#include "factorgraph/engine/bp/BPOptions.h"
#include "framework/FWConnectorClass.h"
#include "framework/FWError.h"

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

    /// @name Inference settings (the parameter `inference`) and results
    /// @{
    // Canonical (InferenceRegistry::canonical), e.g.
    // bp[schedule=seq,tol=1e-09,maxiter=10000,damping=0,threads=1,loopy=0].
    const InferenceSettings& inference() const { return inference_; }
    // Checks and canonicalises; throws FWError naming the graph.
    void setInference(const InferenceSettings& settings);
    void setInference(const std::string& text);
    // The BP part of the settings (defaults when the method is not BP):
    // what trainers run on this graph.
    BPOptions bpOptions() const;
    // The BP settings with the method bp or maxprod (options.maxProduct).
    void setBpOptions(const BPOptions& options);

    // Runs the configured method with the current evidence, keeps the
    // result and the final messages, and notifies observers. Throws FWError.
    // The nodes behind the engine's indices (the order of toDiscreteModel),
    // taken with a model so that an error from a run on another thread can
    // still name them.
    struct ModelNode {
        qint64 id = -1;
        std::string type;
        QString name;
    };
    struct ModelNodes {
        std::vector<ModelNode> factors, variables;
    };
    ModelNodes modelNodes() const;
    // The engine names a factor or variable by its index ("factor 3 ...",
    // location type "factor"/"variable" with the index as id). This names
    // the node instead and puts the error at it; anything else is placed at
    // `graphLocation`.
    static FWError inNodeTerms(const FWError& engineError, const ModelNodes& nodes,
                               const FWErrorLocation& graphLocation);

    const InferenceResult& runInference();
    bool hasResult() const { return hasResult_; }
    const InferenceResult& lastResult() const { return result_; }
    // Empty when there is no current result for the node.
    std::vector<double> marginal(const VariableNode* v) const;
    std::vector<double> factorBelief(const FactorNode* f) const;
    // Messages of the last run (empty for methods without messages, or without a run).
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
    // Setup files before the settings became one value stored the method
    // and its options as separate parameters: read them once.
    void readSeparateSettings(FWParameterSynchronizationInterface& archive);

    InferenceSettings inference_;

    std::unique_ptr<CompiledGraph> compiled_;
    std::unique_ptr<InferenceAlgorithm> algorithm_;  // for compiled_, with inference_
    std::map<const VariableNode*, int> variableIndex_;
    std::map<const FactorNode*, int> factorIndex_;
    InferenceResult result_;
    bool hasResult_ = false;
};
