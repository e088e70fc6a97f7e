#include "gui/commands/RecordTraceCommand.h"

#include "datasources/DataModel.h"

#include <algorithm>

namespace {
// Appends `rows` (one value per quantity each, row after row) to the trace.
void appendRows(DataModel& model, const std::vector<double>& rows) {
    const std::size_t columns = static_cast<std::size_t>(model.quantities().size());
    for (std::size_t row = 0; columns > 0 && row + columns <= rows.size(); row += columns)
        model.appendDataPoint(std::vector<double>(rows.begin() + static_cast<std::ptrdiff_t>(row),
                                                  rows.begin() + static_cast<std::ptrdiff_t>(row + columns)));
}
}  // namespace

RecordTraceCommand::RecordTraceCommand(EditorContext* context, const QString& text, qint64 modelId, int stepsBefore,
                                       std::vector<double> appended)
    : EditorCommand(context, text), modelId_(modelId), stepsBefore_(stepsBefore), appended_(std::move(appended)) {}

void RecordTraceCommand::redo() {
    if (applied_) return;
    DataModel* model = find<DataModel>(modelId_);
    checkNotBusy(model);
    appendRows(*model, appended_);
    model->contentsChanged();
    applied_ = true;
}

void RecordTraceCommand::undo() {
    DataModel* model = find<DataModel>(modelId_);
    checkNotBusy(model);
    // The trace has no truncation: keep the rows before the run, rewrite them.
    const std::size_t columns = static_cast<std::size_t>(model->quantities().size());
    const std::size_t keep = std::min(model->trace().size(), static_cast<std::size_t>(stepsBefore_) * columns);
    const std::vector<double> kept(model->trace().begin(), model->trace().begin() + static_cast<std::ptrdiff_t>(keep));
    model->clearTrace();
    appendRows(*model, kept);
    model->contentsChanged();
    applied_ = false;
}
