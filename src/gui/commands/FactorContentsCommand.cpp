#include "gui/commands/FactorContentsCommand.h"

#include "factorgraph/FactorNode.h"

FactorContentsCommand::FactorContentsCommand(EditorContext* context, qint64 factorId, const QString& text,
                                             Operation operation)
    : EditorCommand(context, text), factorId_(factorId), operation_(std::move(operation)) {}

FactorContentsCommand* FactorContentsCommand::setTable(EditorContext* context, qint64 factorId, const QString& text,
                                                       std::vector<double> table) {
    return new FactorContentsCommand(context, factorId, text,
                                     [table = std::move(table)](FactorNode* f) { f->setTable(table); });
}

void FactorContentsCommand::redo() {
    auto* f = find<FactorNode>(factorId_);
    checkNotBusy(f);
    if (done_) {
        f->setTable(after_);
        return;
    }
    before_ = f->table();
    operation_(f);  // throws FWError before changing anything when refused
    after_ = f->table();
    done_ = true;
}

void FactorContentsCommand::undo() { find<FactorNode>(factorId_)->setTable(before_); }
