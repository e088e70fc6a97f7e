#pragma once

#include "gui/commands/EditorCommand.h"

#include <functional>
#include <vector>

class FactorNode;

// An edit of a factor's table: one cell, an expression, normalising, a fill.
// The operation runs once on the factor (so the engine's own normalise and
// fill are used); redo after undo and undo just swap the stored tables.
class FactorContentsCommand : public EditorCommand {
public:
    using Operation = std::function<void(FactorNode*)>;
    FactorContentsCommand(EditorContext* context, qint64 factorId, const QString& text, Operation operation);
    // Convenience: replace the table by `table`.
    static FactorContentsCommand* setTable(EditorContext* context, qint64 factorId, const QString& text,
                                           std::vector<double> table);
    void redo() override;
    void undo() override;

    std::vector<qint64> objects() const override { return {factorId_}; }

private:
    qint64 factorId_;
    Operation operation_;
    std::vector<double> before_;
    std::vector<double> after_;
    bool done_ = false;
};
