#pragma once

#include "gui/commands/EditorCommand.h"

#include <vector>

// Connects a variable to a factor as its new last axis (the factor grows;
// the new axis is a copy, FactorNode::connect). Undo restores the table.
class ConnectCommand : public EditorCommand {
public:
    ConnectCommand(EditorContext* context, qint64 factorId, qint64 variableId);
    void redo() override;
    void undo() override;

    std::vector<qint64> objects() const override { return {factorId_, variableId_}; }

private:
    qint64 factorId_;
    qint64 variableId_;
    std::vector<double> tableBefore_;
};
