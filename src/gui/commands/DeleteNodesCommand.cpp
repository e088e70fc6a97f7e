#include "gui/commands/DeleteNodesCommand.h"

#include "factorgraph/FactorGraph.h"
#include "factorgraph/FactorNode.h"
#include "factorgraph/VariableNode.h"

#include <algorithm>
#include <set>

DeleteNodesCommand::DeleteNodesCommand(EditorContext* context, qint64 graphId, std::vector<qint64> nodeIds,
                                       std::vector<Connection> connections)
    : EditorCommand(context, QStringLiteral("Delete %1 node(s), %2 connection(s)")
                                 .arg(nodeIds.size())
                                 .arg(connections.size())),
      graphId_(graphId), nodeIds_(std::move(nodeIds)), connections_(std::move(connections)) {}

void DeleteNodesCommand::redo() {
    auto* graph = find<FactorGraph>(graphId_);
    checkNotBusy(graph);
    const std::set<qint64> deleted(nodeIds_.begin(), nodeIds_.end());
    std::vector<FactorNode*> doomedFactors;
    std::vector<VariableNode*> doomedVariables;
    for (qint64 id : nodeIds_) {
        FWSerializable* node = find<FWSerializable>(id);
        if (auto* f = dynamic_cast<FactorNode*>(node)) doomedFactors.push_back(f);
        if (auto* v = dynamic_cast<VariableNode*>(node)) doomedVariables.push_back(v);
    }

    // Everything is captured before anything changes: the factors' tables
    // are the ones undo must give back.
    variables_.clear();
    factors_.clear();
    survivors_.clear();
    for (VariableNode* v : doomedVariables) variables_.push_back(SubtreeSnapshot::capture(v));
    for (FactorNode* f : doomedFactors) factors_.push_back(SubtreeSnapshot::capture(f));
    for (FactorNode* f : graph->factors()) {
        if (deleted.count(f->id())) continue;
        bool touched = false;
        for (VariableNode* v : f->variables())
            touched = touched || deleted.count(v->id()) ||
                      std::find(connections_.begin(), connections_.end(), Connection(f->id(), v->id())) !=
                          connections_.end();
        if (!touched) continue;
        FactorState state{f->id(), {}, f->table()};
        for (VariableNode* v : f->variables()) state.variableIds.push_back(v->id());
        survivors_.push_back(std::move(state));
    }

    for (const Connection& c : connections_) {
        auto* f = dynamic_cast<FactorNode*>(context()->findById(c.first));
        auto* v = dynamic_cast<VariableNode*>(context()->findById(c.second));
        if (f && v && !deleted.count(f->id())) f->disconnect(v);
    }
    for (FactorNode* f : doomedFactors) delete f;
    // A deleted variable disconnects itself from every factor (summing out).
    for (VariableNode* v : doomedVariables) delete v;
    // The graph has reported each removal (ChildRemoved), the factors each
    // broken connection (LinkChanged).
}

void DeleteNodesCommand::undo() {
    auto* graph = find<FactorGraph>(graphId_);
    // Variables first (the factors' links need them), then every node back
    // at its old position, in increasing order so that each index is right.
    std::vector<const SubtreeSnapshot*> restored;
    for (const SubtreeSnapshot& s : variables_) {
        s.restore(graph);
        restored.push_back(&s);
    }
    for (const SubtreeSnapshot& s : factors_) {
        s.restore(graph);
        restored.push_back(&s);
    }
    std::sort(restored.begin(), restored.end(), [](const SubtreeSnapshot* a, const SubtreeSnapshot* b) {
        return a->indexInParent() < b->indexInParent();
    });
    for (const SubtreeSnapshot* s : restored) graph->moveChild(find<FWSerializable>(s->id()), s->indexInParent());
    for (const FactorState& state : survivors_) {
        auto* f = find<FactorNode>(state.factorId);
        for (std::size_t axis = 0; axis < state.variableIds.size(); ++axis) {
            auto* v = find<VariableNode>(state.variableIds[axis]);
            if (f->axisOf(v) < 0) f->connect(v, static_cast<int>(axis));
        }
        f->setTable(state.table);
    }
}
