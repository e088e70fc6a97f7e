#include "gui/commands/MessageDisplayCommand.h"

namespace {
QString describe(MessageDisplayCommand::Action action, std::size_t count) {
    const bool adding = action == MessageDisplayCommand::Action::Add;
    if (count == 1) return adding ? QStringLiteral("add message display") : QStringLiteral("remove message display");
    return (adding ? QStringLiteral("add %1 message displays") : QStringLiteral("remove %1 message displays")).arg(count);
}
}  // namespace

MessageDisplayCommand::MessageDisplayCommand(EditorContext* context, FactorGraphScene* scene, Action action,
                                             std::vector<Spec> displays)
    : EditorCommand(context, describe(action, displays.size())), scene_(scene), action_(action),
      displays_(std::move(displays)) {}

void MessageDisplayCommand::apply(bool insert) {
    added_ = nullptr;
    if (!scene_) return;
    for (const Spec& spec : displays_) {
        if (insert) {
            MessageDisplayItem* item = scene_->insertMessageDisplay(spec);
            if (!added_) added_ = item;
        } else {
            scene_->takeMessageDisplay(spec);
        }
    }
}

void MessageDisplayCommand::redo() { apply(action_ == Action::Add); }
void MessageDisplayCommand::undo() { apply(action_ == Action::Remove); }
