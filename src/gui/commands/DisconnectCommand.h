#pragma once

#include "gui/commands/EditorCommand.h"

#include <vector>

// Removes one connection (the factor shrinks: the axis is summed out).
// Undo reconnects at the same axis and restores the table exactly.
class DisconnectCommand : public EditorCommand {
public:
    DisconnectCommand(EditorContext* context, qint64 factorId, qint64 variableId);
    void redo() override;
    void undo() override;

    std::vector<qint64> objects() const override { return {factorId_, variableId_}; }

private:
    qint64 factorId_;
    qint64 variableId_;
    int axis_ = -1;
    std::vector<double> tableBefore_;
};
