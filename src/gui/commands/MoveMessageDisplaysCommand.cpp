#include "gui/commands/MoveMessageDisplaysCommand.h"

MoveMessageDisplaysCommand::MoveMessageDisplaysCommand(EditorContext* context, FactorGraphScene* scene,
                                                       std::vector<Move> moves)
    : EditorCommand(context, moves.size() == 1 ? QStringLiteral("move message display")
                                               : QStringLiteral("move %1 message displays").arg(moves.size())),
      scene_(scene), moves_(std::move(moves)) {}

void MoveMessageDisplaysCommand::redo() {
    if (dragged_) {
        dragged_ = false;
        return;
    }
    if (!scene_) return;
    for (const Move& m : moves_) scene_->placeMessageDisplay(m.from, m.to);
}

void MoveMessageDisplaysCommand::undo() {
    if (!scene_) return;
    for (const Move& m : moves_) {
        Spec there = m.from;
        there.position = m.to;
        scene_->placeMessageDisplay(there, m.from.position);
    }
}
