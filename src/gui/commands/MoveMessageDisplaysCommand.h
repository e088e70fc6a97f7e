#pragma once

#include "gui/canvas/FactorGraphScene.h"
#include "gui/commands/EditorCommand.h"

#include <QPointer>

#include <vector>

// Message displays dragged to new places on the canvas, as one undo step.
// The drag has moved them already: the first redo does nothing.
class MoveMessageDisplaysCommand : public EditorCommand {
public:
    using Spec = FactorGraphScene::MessageDisplaySpec;
    struct Move {
        Spec from;  // the display, at its old place
        QPointF to;
    };

    MoveMessageDisplaysCommand(EditorContext* context, FactorGraphScene* scene, std::vector<Move> moves);
    void redo() override;
    void undo() override;
    bool changesModel() const override { return false; }

private:
    QPointer<FactorGraphScene> scene_;
    std::vector<Move> moves_;
    bool dragged_ = true;  // the items are where the drag left them
};
