#pragma once

#include "gui/dialogs/ExtendedConnectorClassDialog.h"

class Foo;
class QLineEdit;

// The dialog of the example class Foo (Listing 2.4, Fig. 2.7): the link to
// a FactorGraph comes from ExtendedConnectorClassDialog, this class adds a
// line editor for the content.
class FooDialog : public ExtendedConnectorClassDialog {
    Q_OBJECT
public:
    FooDialog(Foo* foo, QWidget* parentWidget);
    ~FooDialog() override;
    QLineEdit* contentEdit() const { return lineEdit; }

protected:
    void addControls(QBoxLayout* layout) override;
    bool evaluateControls() override;

private:
    QLineEdit* lineEdit = nullptr;
};
