#pragma once

#include "gui/commands/EditorCommand.h"

#include <vector>

// Sets a variable's own evidence: clamped (one-hot), a soft vector, or
// none (an empty vector clears it).
class EvidenceCommand : public EditorCommand {
public:
    EvidenceCommand(EditorContext* context, qint64 variableId, std::vector<double> evidence);
    static EvidenceCommand* clamp(EditorContext* context, qint64 variableId, int state, int states);
    void redo() override;
    void undo() override;

    std::vector<qint64> objects() const override { return {variableId_}; }

private:
    void apply(const std::vector<double>& evidence);
    qint64 variableId_;
    std::vector<double> newEvidence_;
    std::vector<double> oldEvidence_;
};
