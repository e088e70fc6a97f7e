#pragma once

#include "gui/dialogs/SerializableDialog.h"

class FactorGraph;
class QComboBox;
class QDoubleSpinBox;
class QSpinBox;

// Inference settings of a factor graph: method, schedule, damping,
// tolerance, iteration limit, threads (one undo step per OK).
class FactorGraphDialog : public SerializableDialog {
    Q_OBJECT
public:
    FactorGraphDialog(FactorGraph* graph, QWidget* parentWidget);

protected:
    void addControls(QBoxLayout* layout) override;
    bool evaluateControls() override;

private:
    QComboBox* method_ = nullptr;
    QComboBox* schedule_ = nullptr;
    QDoubleSpinBox* damping_ = nullptr;
    QDoubleSpinBox* tolerance_ = nullptr;
    QSpinBox* maxIterations_ = nullptr;
    QSpinBox* threads_ = nullptr;
};
