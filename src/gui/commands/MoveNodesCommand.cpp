#include "gui/commands/MoveNodesCommand.h"

#include "factorgraph/FactorGraph.h"
#include "factorgraph/Node.h"

MoveNodesCommand::MoveNodesCommand(EditorContext* context, std::map<qint64, Move> moves)
    : EditorCommand(context, QStringLiteral("Move %1 node(s)").arg(moves.size())), moves_(std::move(moves)) {}

void MoveNodesCommand::apply(bool forward) {
    FactorGraph* graph = nullptr;
    for (const auto& entry : moves_) {
        auto* node = find<Node>(entry.first);
        node->setPosition(forward ? entry.second.to : entry.second.from);
        graph = node->graph();
    }
    if (graph) graph->reportChange(FWChange::Kind::ParameterChanged);  // the nodes report their moves
}

void MoveNodesCommand::redo() { apply(true); }
void MoveNodesCommand::undo() { apply(false); }

bool MoveNodesCommand::mergeWith(const QUndoCommand* other) {
    auto* next = dynamic_cast<const MoveNodesCommand*>(other);
    if (!next || next->moves_.size() != moves_.size()) return false;
    for (const auto& entry : next->moves_)
        if (!moves_.count(entry.first)) return false;
    for (const auto& entry : next->moves_) moves_[entry.first].to = entry.second.to;
    return true;
}
