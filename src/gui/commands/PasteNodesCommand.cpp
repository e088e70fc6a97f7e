#include "gui/commands/PasteNodesCommand.h"

#include "factorgraph/FactorGraph.h"
#include "factorgraph/FactorNode.h"
#include "framework/ExtendedConnectorClass.h"

PasteNodesCommand::PasteNodesCommand(EditorContext* context, qint64 graphId, std::vector<SubtreeSnapshot> nodes,
                                     std::vector<Link> links)
    : EditorCommand(context, QStringLiteral("Paste %1 node(s)").arg(nodes.size())), graphId_(graphId),
      nodes_(std::move(nodes)), links_(std::move(links)) {}

std::vector<qint64> PasteNodesCommand::nodeIds() const {
    std::vector<qint64> ids;
    for (const SubtreeSnapshot& s : nodes_) ids.push_back(s.id());
    return ids;
}

void PasteNodesCommand::redo() {
    auto* graph = find<FactorGraph>(graphId_);
    checkNotBusy(graph);
    SubtreeSnapshot::restoreAppended(nodes_, graph);
    for (const Link& link : links_) {
        auto* owner = dynamic_cast<ExtendedConnectorClass*>(context()->findById(link.ownerId));
        FWSerializable* target = context()->findById(link.targetId);
        if (!owner || !target) continue;
        try {
            owner->setConnectedSerializable(link.name, target);
        } catch (const FWError&) {
            // The id now names an object of another class: the link stays empty.
        }
    }
}

void PasteNodesCommand::undo() {
    find<FactorGraph>(graphId_);  // throws when the graph is gone
    // Factors first, so that no pasted table is summed out on the way.
    std::vector<FWSerializable*> factors, others;
    for (const SubtreeSnapshot& s : nodes_) {
        FWSerializable* node = find<FWSerializable>(s.id());
        (dynamic_cast<FactorNode*>(node) ? factors : others).push_back(node);
    }
    for (FWSerializable* node : factors) delete node;
    for (FWSerializable* node : others) delete node;
}
