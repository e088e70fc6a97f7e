#pragma once

#include "gui/commands/EditorCommand.h"
#include "gui/commands/SubtreeSnapshot.h"

class FactorGraph;

// File -> Import model: adds a factor graph read from a .fg or .uai file to
// the setup, as its last child, and shows it on the canvas. The graph is
// built and laid out aside (not in the setup) before the command is made;
// the command keeps it as a snapshot, so every redo brings back the same
// ids and undo removes it and shows the graph that was shown before.
class ImportModelCommand : public EditorCommand {
public:
    // `graph` is not part of the setup; the command deletes it.
    ImportModelCommand(EditorContext* context, FactorGraph* graph, const QString& fileName);
    void redo() override;
    void undo() override;
    qint64 graphId() const { return snapshot_.id(); }

private:
    SubtreeSnapshot snapshot_;
    qint64 previousCanvasGraph_ = 0;
};
