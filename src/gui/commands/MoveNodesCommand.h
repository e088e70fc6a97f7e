#pragma once

#include "gui/commands/EditorCommand.h"

#include <QPointF>

#include <map>

// Moves nodes on the canvas. Consecutive moves of the same nodes merge into
// one step, so a drag in many small steps is undone at once.
class MoveNodesCommand : public EditorCommand {
public:
    struct Move {
        QPointF from;
        QPointF to;
    };
    MoveNodesCommand(EditorContext* context, std::map<qint64, Move> moves);
    void redo() override;
    void undo() override;
    int id() const override { return static_cast<int>(CommandMergeId::MoveNodes); }
    bool mergeWith(const QUndoCommand* other) override;

    std::vector<qint64> objects() const override {
        std::vector<qint64> all;
        for (const auto& kv : moves_) all.push_back(kv.first);
        return all;
    }

private:
    void apply(bool forward);
    std::map<qint64, Move> moves_;
};
