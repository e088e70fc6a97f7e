#pragma once

#include "datasources/TraceCsv.h"
#include "gui/commands/EditorCommand.h"

// A trace imported from CSV (File → Import trace), as one undo step: redo
// installs the imported trace (and a RecordedDataModel's quantities), undo
// the one the model had before.
class ImportTraceCommand : public EditorCommand {
public:
    ImportTraceCommand(EditorContext* context, const QString& text, qint64 modelId, TraceCsv::Trace before,
                       TraceCsv::Trace imported);
    void redo() override;
    void undo() override;
    std::vector<qint64> objects() const override { return {modelId_}; }

private:
    void install(const TraceCsv::Trace& trace);

    qint64 modelId_;
    TraceCsv::Trace before_;
    TraceCsv::Trace imported_;
};
