#include "gui/commands/TrainingCommand.h"

#include "factorgraph/FactorGraph.h"
#include "factorgraph/FactorNode.h"
#include "trainers/AbstractTrainer.h"
#include "trainers/GraphTrainer.h"

TrainedState TrainedState::of(GraphTrainer* trainer) {
    TrainedState state;
    if (!trainer) return state;
    if (FactorGraph* graph = trainer->graph())
        for (FactorNode* f : graph->factors()) state.tables[f->id()] = f->table();
    state.trainers[trainer->id()] = FWParameterSnapshot::of(trainer);
    for (AbstractTrainer* child : trainer->trainers()) state.trainers[child->id()] = FWParameterSnapshot::of(child);
    return state;
}

void TrainedState::restore(EditorContext* context) const {
    for (const auto& [id, table] : tables) {
        auto* f = dynamic_cast<FactorNode*>(context->findById(id));
        if (f && f->tableSize() == table.size() && f->table() != table) f->setTable(table);
    }
    for (const auto& [id, snapshot] : trainers) {
        if (FWSerializable* t = context->findById(id)) {
            snapshot.applyTo(t);
            t->contentsChanged();
        }
    }
}

TrainingCommand::TrainingCommand(EditorContext* context, const QString& text, TrainedState before, TrainedState after)
    : EditorCommand(context, text), before_(std::move(before)), after_(std::move(after)) {}

void TrainingCommand::redo() {
    if (applied_) return;
    after_.restore(context());
    applied_ = true;
}

void TrainingCommand::undo() {
    before_.restore(context());
    applied_ = false;
}

std::vector<qint64> TrainingCommand::objects() const {
    std::vector<qint64> ids;
    for (const auto& kv : before_.tables) ids.push_back(kv.first);
    for (const auto& kv : before_.trainers) ids.push_back(kv.first);
    return ids;
}
