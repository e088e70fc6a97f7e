#pragma once

#include "gui/canvas/FactorGraphScene.h"
#include "gui/commands/EditorCommand.h"

#include <QPointer>

#include <vector>

class MessageDisplayItem;

// Adds or removes message displays on the canvas. The displays are part of
// the setup's layout, not of the model, so the command works on the canvas
// scene; a display of a graph not shown now is added to or taken from the
// ones the scene keeps aside for that graph.
class MessageDisplayCommand : public EditorCommand {
public:
    enum class Action { Add, Remove };
    using Spec = FactorGraphScene::MessageDisplaySpec;

    MessageDisplayCommand(EditorContext* context, FactorGraphScene* scene, Action action, std::vector<Spec> displays);
    void redo() override;
    void undo() override;
    // A display changes no model object: no job is in its way.
    bool changesModel() const override { return false; }

    // The item the last redo of an Add put on the canvas (nullptr: none).
    MessageDisplayItem* added() const { return added_; }

private:
    void apply(bool insert);

    QPointer<FactorGraphScene> scene_;
    Action action_;
    std::vector<Spec> displays_;
    MessageDisplayItem* added_ = nullptr;
};
