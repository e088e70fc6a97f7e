#pragma once

#include "framework/FWError.h"
#include "gui/app/EditorContext.h"

#include <QUndoCommand>

#include <vector>

// Merge ids for commands that merge with their successor (Tiled's scheme:
// one central list, so two kinds never collide).
enum class CommandMergeId { MoveNodes = 1, MoveObjectItems = 2 };

// The base of every undo command of the editor. Commands refer to objects
// by id, never by pointer: an object deleted and restored by other commands
// keeps its id (SubtreeSnapshot) but not its address.
class EditorCommand : public QUndoCommand {
public:
    EditorCommand(EditorContext* context, const QString& text) : QUndoCommand(text), context_(context) {}

    // The objects the command changes, by id, for the busy rule
    // (EditorContext::undo / redo refuse while a job uses one of them).
    // Empty: not known, so any running job blocks its undo and redo.
    virtual std::vector<qint64> objects() const { return {}; }
    // True for a command pushed after its change was made (a finished
    // training run): pushing it changes nothing, so no job can be in its way.
    virtual bool appliedBeforePush() const { return false; }
    // False for a command that changes only the editor's layout (a message
    // display): no job can be in the way of it, its undo or its redo.
    virtual bool changesModel() const { return true; }

protected:
    EditorContext* context() const { return context_; }

    // The object with `id`, of class T; throws FWError when it is gone.
    template <class T>
    T* find(qint64 id) const {
        T* object = dynamic_cast<T*>(context_->findById(id));
        if (!object) throw FWError("object " + std::to_string(id) + " no longer exists");
        return object;
    }
    // Refuses structural edits of an object a worker thread is using.
    void checkNotBusy(const FWSerializable* object) const {
        if (context_->isBusy(object))
            throw FWError("'" + object->name().toStdString() + "' is in use by a running job; try again when it is done");
    }

private:
    EditorContext* context_;
};
