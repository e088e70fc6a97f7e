#pragma once

#include "datasources/worlds/WorldGenerators.h"
#include "gui/commands/EditorCommand.h"

// Opens or closes the wall between two neighbouring cells of a MazeWorld
// (MazeWorld::toggleWall). A closing that would cut the maze in two is
// refused by the world: redo throws its FWError and the push is dropped,
// with the maze unchanged. Undo puts the maze back as it was.
class ToggleWallCommand : public EditorCommand {
public:
    ToggleWallCommand(EditorContext* context, qint64 worldId, int position, int neighbour);
    void redo() override;
    void undo() override;
    std::vector<qint64> objects() const override { return {worldId_}; }

private:
    qint64 worldId_;
    int position_, neighbour_;
    Maze before_, after_;
    bool done_ = false;
};
