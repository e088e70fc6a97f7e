#pragma once

#include <QDialog>

#include <vector>

class FactorGraph;
class FWRoot;
class QComboBox;
class QLabel;
class QLineEdit;

// "Create trainers" (Fig. 2.5, left): one factor trainer for each of the
// chosen factors of a graph in one step. The user picks the trainer type
// (every instantiable AbstractTrainer subclass the factory knows, plugins'
// included) and the GraphTrainer that gets them: one of the setup's for
// this graph, or a new one by name.
class CreateTrainersDialog : public QDialog {
    Q_OBJECT
public:
    CreateTrainersDialog(FWRoot* root, FactorGraph* graph, const std::vector<qint64>& factorIds,
                         QWidget* parent = nullptr);

    QString trainerType() const;
    // 0: a new GraphTrainer named newGraphTrainerName().
    qint64 graphTrainerId() const;
    QString newGraphTrainerName() const;
    const std::vector<qint64>& factorIds() const { return factorIds_; }

    // The instantiable factor trainer types, sorted.
    static QStringList trainerTypes();

private:
    std::vector<qint64> factorIds_;
    QComboBox* type_;
    QComboBox* graphTrainer_;
    QLineEdit* newName_;
};
