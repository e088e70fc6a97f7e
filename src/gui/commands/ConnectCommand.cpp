#include "gui/commands/ConnectCommand.h"

#include "factorgraph/FactorGraph.h"
#include "factorgraph/FactorNode.h"
#include "factorgraph/VariableNode.h"

ConnectCommand::ConnectCommand(EditorContext* context, qint64 factorId, qint64 variableId)
    : EditorCommand(context, QStringLiteral("Connect")), factorId_(factorId), variableId_(variableId) {}

void ConnectCommand::redo() {
    auto* f = find<FactorNode>(factorId_);
    auto* v = find<VariableNode>(variableId_);
    checkNotBusy(f);
    setText(QStringLiteral("Connect '%1' to '%2'").arg(v->name(), f->name()));
    tableBefore_ = f->table();
    f->connect(v);
    if (FactorGraph* g = f->graph()) g->reportChange(FWChange::Kind::LinkChanged, f);
}

void ConnectCommand::undo() {
    auto* f = find<FactorNode>(factorId_);
    f->disconnect(find<VariableNode>(variableId_));
    f->setTable(tableBefore_);
    if (FactorGraph* g = f->graph()) g->reportChange(FWChange::Kind::LinkChanged, f);
}
