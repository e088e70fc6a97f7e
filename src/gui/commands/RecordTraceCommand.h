#pragma once

#include "gui/commands/EditorCommand.h"

#include <vector>

// Data points a recording run appended to a DataModel's trace (the Katana
// view's reaching movements), as one undo step. It is pushed after the run
// has appended them, so its first redo does nothing; undo cuts the trace
// back to its length before the run, redo appends the same rows again.
// The device itself (where the arm stands) is not part of the step.
class RecordTraceCommand : public EditorCommand {
public:
    // `appended`: the new rows, one value per quantity each, row after row.
    RecordTraceCommand(EditorContext* context, const QString& text, qint64 modelId, int stepsBefore,
                       std::vector<double> appended);
    void redo() override;
    void undo() override;
    std::vector<qint64> objects() const override { return {modelId_}; }
    bool appliedBeforePush() const override { return true; }

private:
    qint64 modelId_;
    int stepsBefore_;
    std::vector<double> appended_;
    bool applied_ = true;  // the run itself did the first redo
};
