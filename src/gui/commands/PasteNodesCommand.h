#pragma once

#include "gui/commands/EditorCommand.h"
#include "gui/commands/SubtreeSnapshot.h"

#include <QString>

#include <vector>

// Edit -> Paste on the canvas: adds nodes built aside from a clipboard
// fragment (NodeClipboard) to a factor graph, with their tables and the
// connections among them, as one step. The nodes are kept as snapshots, so
// every redo brings back the same ids; undo removes them again.
class PasteNodesCommand : public EditorCommand {
public:
    // A link from a pasted node to an object already in the setup (kept
    // when pasting into the setup the nodes were copied from).
    struct Link {
        qint64 ownerId;
        QString name;
        qint64 targetId;
    };

    // `nodes`: snapshots of the nodes built aside, in any order (all exist
    // before any connection is made); `links` are set after them.
    PasteNodesCommand(EditorContext* context, qint64 graphId, std::vector<SubtreeSnapshot> nodes,
                      std::vector<Link> links);
    void redo() override;
    void undo() override;

    std::vector<qint64> nodeIds() const;
    std::vector<qint64> objects() const override { return {graphId_}; }

private:
    qint64 graphId_;
    std::vector<SubtreeSnapshot> nodes_;
    std::vector<Link> links_;
};
