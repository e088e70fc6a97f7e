#include "gui/commands/ToggleWallCommand.h"

#include "datasources/worlds/MazeWorld.h"

#include <QCoreApplication>

ToggleWallCommand::ToggleWallCommand(EditorContext* context, qint64 worldId, int position, int neighbour)
    : EditorCommand(context, QCoreApplication::translate("ToggleWallCommand", "Toggle wall %1 | %2")
                                 .arg(position)
                                 .arg(neighbour)),
      worldId_(worldId), position_(position), neighbour_(neighbour) {}

void ToggleWallCommand::redo() {
    auto* world = find<MazeWorld>(worldId_);
    checkNotBusy(world);
    if (done_) {
        world->setMaze(after_);
        return;
    }
    before_ = world->maze();
    const bool wasWall = world->hasWallBetween(position_, neighbour_);
    world->toggleWall(position_, neighbour_);  // throws, changing nothing, when refused
    after_ = world->maze();
    setText(QCoreApplication::translate("ToggleWallCommand", "%1 wall between cells %2 and %3")
                .arg(wasWall ? QCoreApplication::translate("ToggleWallCommand", "Open")
                             : QCoreApplication::translate("ToggleWallCommand", "Close"))
                .arg(position_)
                .arg(neighbour_));
    done_ = true;
}

void ToggleWallCommand::undo() {
    auto* world = find<MazeWorld>(worldId_);
    checkNotBusy(world);
    world->setMaze(before_);
}
