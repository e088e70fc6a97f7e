#pragma once

#include "gui/dialogs/ExtendedConnectorClassDialog.h"

// The dialog of any object without one of its own: its links (if it has
// any) and its parameters in an editable properties tree.
class PropertiesDialog : public ExtendedConnectorClassDialog {
    Q_OBJECT
public:
    PropertiesDialog(FWSerializable* serializable, QWidget* parentWidget);

protected:
    void addControls(QBoxLayout* layout) override;
};
