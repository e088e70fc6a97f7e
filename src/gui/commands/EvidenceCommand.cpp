#include "gui/commands/EvidenceCommand.h"

#include "factorgraph/FactorGraph.h"
#include "factorgraph/VariableNode.h"

namespace {
QString describe(const std::vector<double>& evidence) {
    if (evidence.empty()) return QStringLiteral("Clear evidence");
    int hot = -1, nonZero = 0;
    for (std::size_t i = 0; i < evidence.size(); ++i)
        if (evidence[i] != 0) {
            ++nonZero;
            hot = static_cast<int>(i);
        }
    if (nonZero == 1 && evidence[static_cast<std::size_t>(hot)] == 1.0)
        return QStringLiteral("Clamp to state %1").arg(hot);
    return QStringLiteral("Set soft evidence");
}
}  // namespace

EvidenceCommand::EvidenceCommand(EditorContext* context, qint64 variableId, std::vector<double> evidence)
    : EditorCommand(context, describe(evidence)), variableId_(variableId), newEvidence_(std::move(evidence)) {}

EvidenceCommand* EvidenceCommand::clamp(EditorContext* context, qint64 variableId, int state, int states) {
    std::vector<double> e(static_cast<std::size_t>(std::max(states, 0)), 0.0);
    if (state >= 0 && state < states) e[static_cast<std::size_t>(state)] = 1.0;
    return new EvidenceCommand(context, variableId, std::move(e));
}

void EvidenceCommand::apply(const std::vector<double>& evidence) {
    auto* v = find<VariableNode>(variableId_);
    if (evidence.empty())
        v->clearEvidence();
    else
        v->setSoftEvidence(evidence);  // validates; a one-hot vector is a clamp
    if (FactorGraph* g = v->graph()) g->reportChange(FWChange::Kind::ParameterChanged, v);
}

void EvidenceCommand::redo() {
    auto* v = find<VariableNode>(variableId_);
    checkNotBusy(v);
    oldEvidence_ = v->localEvidence();
    apply(newEvidence_);
}

void EvidenceCommand::undo() { apply(oldEvidence_); }
