#pragma once

#include "gui/dialogs/ExtendedConnectorClassDialog.h"

class QCheckBox;
class QComboBox;
class QLineEdit;
class QSpinBox;
class VariableNode;

// A variable's states, its evidence (none, clamped, soft vector), whether it
// is observed, and (from ExtendedConnectorClassDialog) the link to an
// evidence source, offering only objects that can provide evidence.
class VariableNodeDialog : public ExtendedConnectorClassDialog {
    Q_OBJECT
public:
    VariableNodeDialog(VariableNode* variable, QWidget* parentWidget);

protected:
    void addControls(QBoxLayout* layout) override;
    bool evaluateControls() override;
    bool acceptsCandidate(const QString& linkName, FWSerializable* candidate) const override;

private:
    QSpinBox* states_ = nullptr;
    QCheckBox* observed_ = nullptr;
    QComboBox* evidenceKind_ = nullptr;
    QSpinBox* clampState_ = nullptr;
    QLineEdit* soft_ = nullptr;
};
