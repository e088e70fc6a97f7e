#pragma once

#include "gui/dialogs/ExtendedConnectorClassDialog.h"

class FactorNode;
class FactorTableWidget;
class QComboBox;
class QLabel;
class QLineEdit;

// The factor node dialog (Fig. 2.2): the table as grey values, one 2-D
// slice at a time, and one-click edits, each an undo step: a cell (click
// it), an expression over all entries (FactorExpression), normalising the
// whole table or along one axis (a CPD), and uniform / random fills.
class FactorNodeDialog : public ExtendedConnectorClassDialog {
    Q_OBJECT
public:
    FactorNodeDialog(FactorNode* factor, QWidget* parentWidget);

    FactorTableWidget* table() const { return table_; }
    QLineEdit* expressionEdit() const { return expression_; }
    QLabel* expressionError() const { return error_; }

    /// @name The edits (what the buttons do); false when refused
    /// @{
    bool applyExpression();
    bool setCell(const std::vector<int>& states, double value);
    bool normalizeWhole();
    bool normalizeAlongAxis(int axis);
    bool fillUniform();
    bool fillRandom();
    /// @}

protected:
    void addControls(QBoxLayout* layout) override;

private:
    FactorNode* factor() const;
    void refresh();
    void editCell(const std::vector<int>& states);

    FactorTableWidget* table_ = nullptr;
    QLineEdit* expression_ = nullptr;
    QLabel* error_ = nullptr;
    QLabel* identifiers_ = nullptr;
    QComboBox* cpdAxis_ = nullptr;
};
