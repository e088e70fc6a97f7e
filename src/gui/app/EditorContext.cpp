#include "gui/app/EditorContext.h"

#include "gui/commands/EditorCommand.h"

#include "factorgraph/FactorGraph.h"
#include "framework/FWError.h"
#include "gui/jobs/InferenceResults.h"

#include <QUndoStack>

EditorContext::EditorContext(QObject* parent)
    : QObject(parent), root_(std::make_unique<FWRoot>()), undoStack_(new QUndoStack(this)),
      results_(new InferenceResults(this)) {
    connect(undoStack_, &QUndoStack::indexChanged, this, [this] { emit modelEdited(); });
}

EditorContext::~EditorContext() {
    // Commands refer to objects by id only, but clear them before the tree
    // goes so that none outlives what it describes. Nobody may hear of it:
    // the window that listens is being destroyed too.
    blockSignals(true);
    undoStack_->blockSignals(true);
    undoStack_->clear();
}

void EditorContext::replaceRoot(std::unique_ptr<FWRoot> root) {
    undoStack_->clear();
    results_->clearAll();
    selectedId_ = 0;
    canvasGraphId_ = 0;
    busy_.clear();
    // Views drop their pointers into the old tree on setupReplaced, so the
    // old tree is deleted only afterwards.
    std::unique_ptr<FWRoot> old = std::move(root_);
    root_ = root ? std::move(root) : std::make_unique<FWRoot>();
    for (FWSerializable* child : root_->children())
        if (auto* graph = dynamic_cast<FactorGraph*>(child)) {
            canvasGraphId_ = graph->id();
            break;
        }
    emit selectionChanged(nullptr);
    emit setupReplaced();
    old.reset();
}

FWSerializable* EditorContext::findById(qint64 id) const { return id > 0 ? root_->findById(id) : nullptr; }

bool EditorContext::push(QUndoCommand* command) {
    // The busy rule for edits: a command that changes an object a job uses
    // is refused before it runs.
    const auto* editorCommand = dynamic_cast<const EditorCommand*>(command);
    if (!busy_.isEmpty() && editorCommand && !editorCommand->appliedBeforePush()) {
        for (qint64 id : editorCommand->objects()) {
            const FWSerializable* o = findById(id);
            if (o && isBusy(o)) {
                lastRefusal_ = QStringLiteral("Cannot %1 now: '%2' is in use by a running job")
                                   .arg(command->text().isEmpty() ? QStringLiteral("edit") : command->text(), o->name());
                delete command;
                emit statusMessage(lastRefusal_);
                emit modelEdited();
                return false;
            }
        }
    }
    try {
        undoStack_->push(command);
        return true;
    } catch (const FWError& e) {
        delete command;
        lastRefusal_ = errorText(e);
        emit statusMessage(lastRefusal_);
        emit modelEdited();
        return false;
    }
}

FWSerializable* EditorContext::selected() const { return findById(selectedId_); }

void EditorContext::select(FWSerializable* object) {
    const qint64 id = object ? object->id() : 0;
    if (id == selectedId_) return;
    selectedId_ = id;
    emit selectionChanged(object);
}

void EditorContext::setBusy(qint64 id, bool busy) {
    if (busy)
        busy_.insert(id);
    else
        busy_.remove(id);
    emit busyChanged();
}

bool EditorContext::isBusy(const FWSerializable* object) const {
    for (const FWSerializable* o = object; o; o = o->parent())
        if (busy_.contains(o->id())) return true;
    return false;
}

bool EditorContext::refuseIfBusy(const FWSerializable* object, const QString& what) {
    if (!isBusy(object)) return false;
    emit statusMessage(QStringLiteral("Cannot %1 now: '%2' is in use by a running job").arg(what, object->name()));
    return true;
}

bool EditorContext::undo() { return stepHistory(true); }
bool EditorContext::redo() { return stepHistory(false); }

bool EditorContext::stepHistory(bool back) {
    const int index = back ? undoStack_->index() - 1 : undoStack_->index();
    if (index < 0 || index >= undoStack_->count()) return false;
    const QUndoCommand* command = undoStack_->command(index);
    const QString what = back ? QStringLiteral("undo") : QStringLiteral("redo");
    const auto* editorCommand = dynamic_cast<const EditorCommand*>(command);
    const bool layoutOnly = editorCommand && !editorCommand->changesModel();
    if (!busy_.isEmpty() && !layoutOnly) {
        const std::vector<qint64> ids = editorCommand ? editorCommand->objects() : std::vector<qint64>();
        QString user;
        for (qint64 id : ids)
            if (const FWSerializable* o = findById(id); o && isBusy(o)) user = o->name();
        if (ids.empty() || !user.isEmpty()) {
            emit statusMessage(user.isEmpty()
                                   ? QStringLiteral("Cannot %1 '%2' now: a job is running").arg(what, command->text())
                                   : QStringLiteral("Cannot %1 '%2' now: '%3' is in use by a running job")
                                         .arg(what, command->text(), user));
            return false;
        }
    }
    try {
        if (back)
            undoStack_->undo();
        else
            undoStack_->redo();
    } catch (const FWError& e) {
        emit statusMessage(errorText(e));
        emit modelEdited();
        return false;
    }
    return true;
}

QString EditorContext::errorText(const FWError& error) const {
    const FWError::Location& where = error.where();
    FWSerializable* object = where.objectId >= 0 ? findById(where.objectId) : nullptr;
    if (!object) return QString::fromStdString(error.what());
    int sameName = 0;
    root_->forEachDescendant([&](FWSerializable* o) { sameName += o->name() == object->name() ? 1 : 0; });
    std::string who = "'" + object->name().toStdString() + "'";
    if (sameName > 1 || object->name().isEmpty()) who += " (id " + std::to_string(where.objectId) + ")";
    if (!where.parameter.empty()) who += ", parameter '" + where.parameter + "'";
    // The file and position stay as they are; the object part is ours.
    FWError::Location rest = where;
    rest.objectId = -1;
    rest.objectType.clear();
    rest.parameter.clear();
    return QString::fromStdString(FWError(who + ": " + error.problem(), rest).what());
}

FactorGraph* EditorContext::canvasGraph() const { return dynamic_cast<FactorGraph*>(findById(canvasGraphId_)); }

void EditorContext::setCanvasGraph(FactorGraph* graph) {
    const qint64 id = graph ? graph->id() : 0;
    if (id == canvasGraphId_) return;
    canvasGraphId_ = id;
    emit canvasGraphChanged(graph);
}
