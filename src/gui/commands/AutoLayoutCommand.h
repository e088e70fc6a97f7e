#pragma once

#include "gui/commands/MoveNodesCommand.h"

// Edit -> Auto layout: every node of the graph moved to where GraphLayout
// put it, as one undo step. Unlike a drag it never merges with the moves
// before or after it, so Undo gives back exactly the positions it replaced.
class AutoLayoutCommand : public MoveNodesCommand {
public:
    AutoLayoutCommand(EditorContext* context, std::map<qint64, Move> moves, const QString& engine);
    int id() const override { return -1; }
    bool mergeWith(const QUndoCommand* other) override {
        (void)other;
        return false;
    }
};
