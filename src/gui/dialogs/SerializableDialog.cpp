#include "gui/dialogs/SerializableDialog.h"

#include "framework/FWError.h"
#include "framework/FWPropertiesModel.h"
#include "framework/FWSerializable.h"
#include "gui/app/ChangeCoalescer.h"
#include "gui/app/EditorContext.h"
#include "gui/commands/PropertyChangeCommand.h"

#include <QDialogButtonBox>
#include <QMessageBox>
#include <QUndoStack>
#include <QVBoxLayout>

SerializableDialog::SerializableDialog(FWSerializable* serializable, QWidget* parentWidget)
    : QDialog(parentWidget), serializable_(serializable), lifetime_(new ChangeCoalescer(this)) {
    if (serializable_) {
        setWindowTitle(QStringLiteral("%1 (%2)").arg(serializable_->name(), serializable_->getType()));
        lifetime_->watch(serializable_);
    }
    // An object deleted while its dialog is open (undo, another view):
    // the dialog has nothing left to edit.
    connect(lifetime_, &ChangeCoalescer::watchedDestroyed, this, [this] {
        serializable_ = nullptr;
        reject();
    });
}

SerializableDialog::~SerializableDialog() = default;

void SerializableDialog::setUpControls() {
    if (controlsReady_) return;
    controlsReady_ = true;
    auto* layout = new QVBoxLayout(this);
    addControls(layout);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    connect(buttons, &QDialogButtonBox::accepted, this, &SerializableDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &SerializableDialog::reject);
    layout->addWidget(buttons);
}

void SerializableDialog::showEvent(QShowEvent* event) {
    setUpControls();
    QDialog::showEvent(event);
}

void SerializableDialog::addControls(QBoxLayout* layout) { (void)layout; }

bool SerializableDialog::evaluateControls() { return true; }

void SerializableDialog::accept() {
    if (!serializable_) {
        QDialog::reject();
        return;
    }
    if (context_) context_->undoStack()->beginMacro(windowTitle());
    const bool ok = evaluateControls();
    if (context_) context_->undoStack()->endMacro();
    if (ok) QDialog::accept();
}

bool SerializableDialog::run(QUndoCommand* command) {
    if (context_) {
        if (!context_->push(command)) {
            reportProblem(context_->lastRefusal());
            return false;
        }
        return true;
    }
    try {
        command->redo();
        delete command;
        return true;
    } catch (const FWError& e) {
        delete command;
        reportProblem(QString::fromStdString(e.what()));
        return false;
    }
}

bool SerializableDialog::applyParameter(const QString& section, const QString& parameter, const QVariant& value) {
    if (!serializable_) return false;
    if (FWPropertiesModel::currentValue(serializable_, section, parameter) == value) return true;
    if (context_) return run(new PropertyChangeCommand(context_, serializable_->id(), section, parameter, value));
    QString error;
    if (FWPropertiesModel::applyEdit(serializable_, section, parameter, value, &error)) return true;
    reportProblem(error);
    return false;
}

void SerializableDialog::reportProblem(const QString& message) {
    if (context_) context_->showStatus(message);
    if (isVisible()) QMessageBox::warning(this, windowTitle(), message);
}
