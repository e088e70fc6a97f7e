#pragma once

#include "gui/commands/EditorCommand.h"

#include <map>
#include <vector>

class FactorGraph;
class HnnTrainer;

// A finished HNN training run as one undo step: the factor tables the run
// changed (before and after, by id) and the trainer's count of steps
// trained. Like TrainingCommand it is pushed after the run has changed the
// setup; undo restores the tables and the count from before the run, redo
// those after it.
class HnnTrainingCommand : public EditorCommand {
public:
    struct State {
        std::map<qint64, std::vector<double>> tables;
        long stepsTrained = 0;
        // Every factor table of the trainer's graph and the trainer's count.
        static State of(const HnnTrainer& trainer);
    };

    // Keeps only the tables that differ between before and after.
    HnnTrainingCommand(EditorContext* context, const QString& text, qint64 trainerId, State before, State after);
    void redo() override;
    void undo() override;
    std::vector<qint64> objects() const override;
    bool appliedBeforePush() const override { return true; }

    int changedTables() const { return static_cast<int>(before_.tables.size()); }

private:
    void apply(const State& state);

    qint64 trainerId_;
    State before_, after_;
    bool applied_ = true;  // the run itself did the first redo
};
