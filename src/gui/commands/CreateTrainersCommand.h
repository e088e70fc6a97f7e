#pragma once

#include "gui/commands/EditorCommand.h"

#include <QString>

#include <vector>

// Creates one factor trainer (any AbstractTrainer subclass) per factor under
// a GraphTrainer, each linked to its factor (the dialog of Fig. 2.5, left),
// as one step; with graphTrainerId 0 it first creates the GraphTrainer too,
// at the end of the setup, linked to the factors' graph (and to the setup's
// data model when there is exactly one). Redo after undo brings back the
// same ids.
class CreateTrainersCommand : public EditorCommand {
public:
    struct Trainer {
        qint64 factorId;
        QString name;
    };
    CreateTrainersCommand(EditorContext* context, qint64 graphId, qint64 graphTrainerId, const QString& newGraphTrainerName,
                          const QString& trainerType, std::vector<Trainer> trainers);
    void redo() override;
    void undo() override;

    // Known after the first redo.
    qint64 graphTrainerId() const { return graphTrainerId_; }
    const std::vector<qint64>& trainerIds() const { return trainerIds_; }

    std::vector<qint64> objects() const override;

private:
    qint64 graphId_;
    qint64 graphTrainerId_;
    bool createsGraphTrainer_;
    QString newGraphTrainerName_;
    QString type_;
    std::vector<Trainer> trainers_;
    std::vector<qint64> trainerIds_;
};
