#include "gui/dialogs/ExtendedConnectorClassDialog.h"

#include "framework/ExtendedConnectorClass.h"
#include "gui/commands/SetLinkCommand.h"

#include <QBoxLayout>
#include <QComboBox>
#include <QFormLayout>
#include <QLabel>

ExtendedConnectorClassDialog::ExtendedConnectorClassDialog(FWSerializable* serializable, QWidget* parentWidget)
    : SerializableDialog(serializable, parentWidget) {}

QComboBox* ExtendedConnectorClassDialog::linkBox(const QString& linkName) const {
    for (const LinkBox& b : boxes_)
        if (b.linkName == linkName) return b.box;
    return nullptr;
}

bool ExtendedConnectorClassDialog::acceptsCandidate(const QString& linkName, FWSerializable* candidate) const {
    (void)linkName;
    (void)candidate;
    return true;
}

void ExtendedConnectorClassDialog::addControls(QBoxLayout* layout) {
    SerializableDialog::addControls(layout);
    auto* object = dynamic_cast<ExtendedConnectorClass*>(getSerializable());
    if (!object || object->connectedSerializables().empty()) return;
    auto* form = new QFormLayout;
    for (const ExtendedConnectorClass::ConnectedSerializable& link : object->connectedSerializables()) {
        auto* box = new QComboBox(this);
        box->addItem(tr("(none)"), QVariant::fromValue<qint64>(0));
        FWSerializable* current = link.get();
        for (FWSerializable* candidate : object->candidatesFor(link.name)) {
            if (!acceptsCandidate(link.name, candidate)) continue;
            box->addItem(QStringLiteral("%1 (%2, %3)").arg(candidate->name(), candidate->getType()).arg(candidate->id()),
                         QVariant::fromValue<qint64>(candidate->id()));
            if (candidate == current) box->setCurrentIndex(box->count() - 1);
        }
        form->addRow(link.label, box);
        boxes_.push_back({link.name, box});
    }
    layout->addLayout(form);
}

bool ExtendedConnectorClassDialog::evaluateControls() {
    auto* object = dynamic_cast<ExtendedConnectorClass*>(getSerializable());
    if (!object) return SerializableDialog::evaluateControls();
    for (const LinkBox& b : boxes_) {
        const qint64 chosen = b.box->currentData().toLongLong();
        qint64 current = 0;
        for (const auto& link : object->connectedSerializables())
            if (link.name == b.linkName && link.get()) current = link.get()->id();
        if (chosen != current && !run(new SetLinkCommand(context(), object->id(), b.linkName, chosen))) return false;
    }
    return SerializableDialog::evaluateControls();
}
