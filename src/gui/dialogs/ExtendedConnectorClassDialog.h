#pragma once

#include "gui/dialogs/SerializableDialog.h"

#include <vector>

class ExtendedConnectorClass;
class QComboBox;

// A dialog that offers one combo box per declared link of an
// ExtendedConnectorClass (Table 2.3), filled with candidatesFor(); OK
// relinks through undoable SetLinkCommands. Subclasses add their own
// controls after calling addControls() of this class (Listing 2.4).
class ExtendedConnectorClassDialog : public SerializableDialog {
    Q_OBJECT
public:
    ExtendedConnectorClassDialog(FWSerializable* serializable, QWidget* parentWidget);

    // The combo box of a link (for tests); nullptr for an unknown name.
    QComboBox* linkBox(const QString& linkName) const;

protected:
    void addControls(QBoxLayout* layout) override;
    bool evaluateControls() override;
    // Which candidates a link offers; all of candidatesFor() by default.
    virtual bool acceptsCandidate(const QString& linkName, FWSerializable* candidate) const;

private:
    struct LinkBox {
        QString linkName;
        QComboBox* box;
    };
    std::vector<LinkBox> boxes_;
};
