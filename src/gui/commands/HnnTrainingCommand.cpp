#include "gui/commands/HnnTrainingCommand.h"

#include "factorgraph/FactorGraph.h"
#include "factorgraph/FactorNode.h"
#include "trainers/hnn/HnnTrainer.h"

HnnTrainingCommand::State HnnTrainingCommand::State::of(const HnnTrainer& trainer) {
    State state;
    state.stepsTrained = trainer.stepsTrained();
    if (FactorGraph* graph = trainer.graph())
        for (FactorNode* f : graph->factors()) state.tables[f->id()] = f->table();
    return state;
}

HnnTrainingCommand::HnnTrainingCommand(EditorContext* context, const QString& text, qint64 trainerId, State before,
                                       State after)
    : EditorCommand(context, text), trainerId_(trainerId), before_(std::move(before)), after_(std::move(after)) {
    for (auto it = before_.tables.begin(); it != before_.tables.end();) {
        auto other = after_.tables.find(it->first);
        if (other != after_.tables.end() && other->second == it->second) {
            after_.tables.erase(other);
            it = before_.tables.erase(it);
        } else {
            ++it;
        }
    }
}

void HnnTrainingCommand::apply(const State& state) {
    for (const auto& [id, table] : state.tables) {
        auto* f = dynamic_cast<FactorNode*>(context()->findById(id));
        if (f && f->tableSize() == table.size() && f->table() != table) f->setTable(table);
    }
    if (auto* trainer = dynamic_cast<HnnTrainer*>(context()->findById(trainerId_)))
        trainer->setStepsTrained(state.stepsTrained);
}

void HnnTrainingCommand::redo() {
    if (applied_) return;
    apply(after_);
    applied_ = true;
}

void HnnTrainingCommand::undo() {
    apply(before_);
    applied_ = false;
}

std::vector<qint64> HnnTrainingCommand::objects() const {
    std::vector<qint64> ids{trainerId_};
    for (const auto& kv : before_.tables) ids.push_back(kv.first);
    return ids;
}
