#include "gui/commands/DisconnectCommand.h"

#include "factorgraph/FactorGraph.h"
#include "factorgraph/FactorNode.h"
#include "factorgraph/VariableNode.h"

DisconnectCommand::DisconnectCommand(EditorContext* context, qint64 factorId, qint64 variableId)
    : EditorCommand(context, QStringLiteral("Disconnect")), factorId_(factorId), variableId_(variableId) {}

void DisconnectCommand::redo() {
    auto* f = find<FactorNode>(factorId_);
    auto* v = find<VariableNode>(variableId_);
    checkNotBusy(f);
    axis_ = f->axisOf(v);
    if (axis_ < 0) throw FWError("'" + v->name().toStdString() + "' is not connected to '" + f->name().toStdString() + "'");
    setText(QStringLiteral("Disconnect '%1' from '%2'").arg(v->name(), f->name()));
    tableBefore_ = f->table();
    f->disconnect(v);
    if (FactorGraph* g = f->graph()) g->reportChange(FWChange::Kind::LinkChanged, f);
}

void DisconnectCommand::undo() {
    auto* f = find<FactorNode>(factorId_);
    f->connect(find<VariableNode>(variableId_), axis_);
    f->setTable(tableBefore_);
    if (FactorGraph* g = f->graph()) g->reportChange(FWChange::Kind::LinkChanged, f);
}
