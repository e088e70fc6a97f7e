#include "gui/commands/ResizeVariableCommand.h"

#include "factorgraph/FactorGraph.h"
#include "factorgraph/FactorNode.h"
#include "factorgraph/VariableNode.h"

ResizeVariableCommand::ResizeVariableCommand(EditorContext* context, qint64 variableId, int newStates)
    : EditorCommand(context, QStringLiteral("Resize variable to %1 states").arg(newStates)), variableId_(variableId),
      newStates_(newStates) {}

void ResizeVariableCommand::redo() {
    auto* v = find<VariableNode>(variableId_);
    checkNotBusy(v);
    oldStates_ = v->states();
    oldEvidence_ = v->localEvidence();
    oldTables_.clear();
    for (FactorNode* f : v->connectedFactors()) oldTables_[f->id()] = f->table();
    v->setStates(newStates_);
    if (FactorGraph* g = v->graph()) g->reportChange(FWChange::Kind::ParameterChanged, v);
}

void ResizeVariableCommand::undo() {
    auto* v = find<VariableNode>(variableId_);
    v->setStates(oldStates_);
    for (const auto& entry : oldTables_) find<FactorNode>(entry.first)->setTable(entry.second);
    if (!oldEvidence_.empty()) v->setSoftEvidence(oldEvidence_);
    if (FactorGraph* g = v->graph()) g->reportChange(FWChange::Kind::ParameterChanged, v);
}
