#include "gui/dialogs/PropertiesDialog.h"

#include "framework/FWSerializable.h"
#include "gui/properties/PropertiesWindow.h"
#include "gui/views/ViewRegistry.h"

#include <QBoxLayout>

REGISTER_DIALOG(FWSerializable, PropertiesDialog)

PropertiesDialog::PropertiesDialog(FWSerializable* serializable, QWidget* parentWidget)
    : ExtendedConnectorClassDialog(serializable, parentWidget) {
    resize(420, 480);
}

void PropertiesDialog::addControls(QBoxLayout* layout) {
    ExtendedConnectorClassDialog::addControls(layout);
    if (!context()) return;
    auto* properties = new PropertiesWindow(context(), false, this);
    properties->setSerializable(getSerializable());
    layout->addWidget(properties);
}
