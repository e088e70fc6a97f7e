#pragma once

#include "gui/commands/EditorCommand.h"

#include <map>
#include <vector>

// Changes a variable's number of states. Every connected factor is
// resampled along its axis and the evidence dropped (VariableNode::setStates);
// undo puts back the old tables and evidence exactly, not a resampled copy.
class ResizeVariableCommand : public EditorCommand {
public:
    ResizeVariableCommand(EditorContext* context, qint64 variableId, int newStates);
    void redo() override;
    void undo() override;

    std::vector<qint64> objects() const override { return {variableId_}; }

private:
    qint64 variableId_;
    int newStates_;
    int oldStates_ = 0;
    std::vector<double> oldEvidence_;
    std::map<qint64, std::vector<double>> oldTables_;  // by factor id
};
