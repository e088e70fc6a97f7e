#include "gui/commands/ImportTraceCommand.h"

#include "datasources/DataModel.h"

ImportTraceCommand::ImportTraceCommand(EditorContext* context, const QString& text, qint64 modelId,
                                       TraceCsv::Trace before, TraceCsv::Trace imported)
    : EditorCommand(context, text), modelId_(modelId), before_(std::move(before)), imported_(std::move(imported)) {}

void ImportTraceCommand::install(const TraceCsv::Trace& trace) {
    DataModel* model = find<DataModel>(modelId_);
    checkNotBusy(model);
    TraceCsv::install(*model, trace);
}

void ImportTraceCommand::redo() { install(imported_); }

void ImportTraceCommand::undo() { install(before_); }
