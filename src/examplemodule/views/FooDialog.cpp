#include "examplemodule/views/FooDialog.h"

#include "examplemodule/Foo.h"
#include "gui/views/ViewRegistry.h"

#include <QBoxLayout>
#include <QLineEdit>

REGISTER_DIALOG(Foo, FooDialog)

FooDialog::FooDialog(Foo* foo, QWidget* parentWidget) : ExtendedConnectorClassDialog(foo, parentWidget) {}

FooDialog::~FooDialog() = default;

void FooDialog::addControls(QBoxLayout* layout) {
    ExtendedConnectorClassDialog::addControls(layout);
    Foo* foo = dynamic_cast<Foo*>(getSerializable());
    lineEdit = new QLineEdit(foo ? foo->content : QString(), this);
    layout->addWidget(lineEdit);
}

bool FooDialog::evaluateControls() {
    // Listing 2.4 assigns foo->content and calls contentsChanged(); going
    // through the parameter makes the change undoable and notifies the
    // visualizers just the same.
    if (dynamic_cast<Foo*>(getSerializable()) &&
        !applyParameter(QStringLiteral("Foo"), QStringLiteral("content"), lineEdit->text()))
        return false;
    return ExtendedConnectorClassDialog::evaluateControls();
}
