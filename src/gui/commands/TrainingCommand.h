#pragma once

#include "framework/FWParameterSnapshot.h"
#include "gui/commands/EditorCommand.h"

#include <map>
#include <vector>

class GraphTrainer;

// What a training run changes: the trained graph's factor tables and the
// state of the trainer and its child trainers (steps done, log-likelihood
// history, learning rates, ...), by id.
struct TrainedState {
    static TrainedState of(GraphTrainer* trainer);
    // Writes the state back; objects deleted since are skipped.
    void restore(EditorContext* context) const;

    std::map<qint64, std::vector<double>> tables;
    std::map<qint64, FWParameterSnapshot> trainers;
};

// A finished training run as one undo step. It is pushed after the run has
// already changed the setup, so its first redo does nothing; undo restores
// the state before the run, redo the state after it.
class TrainingCommand : public EditorCommand {
public:
    TrainingCommand(EditorContext* context, const QString& text, TrainedState before, TrainedState after);
    void redo() override;
    void undo() override;
    std::vector<qint64> objects() const override;
    bool appliedBeforePush() const override { return true; }

private:
    TrainedState before_, after_;
    bool applied_ = true;  // the run itself did the first redo
};
