#include "gui/dialogs/FactorGraphDialog.h"

#include "factorgraph/FactorGraph.h"
#include "factorgraph/engine/InferenceRegistry.h"
#include "framework/FWError.h"
#include "framework/FWPropertiesModel.h"
#include "gui/app/EditorContext.h"
#include "gui/views/ViewRegistry.h"

#include <QBoxLayout>
#include <QComboBox>
#include <QFormLayout>
#include <QLabel>
#include <QMenu>
#include <QLineEdit>

REGISTER_DIALOG(FactorGraph, FactorGraphDialog)

namespace {
// The graph's own entries in its right-click menu (configuration window).
const bool graphMenuRegistered = ViewRegistry::instance().registerMenuExtension(
    QStringLiteral("FactorGraph"), [](FWSerializable* object, EditorContext* context, QMenu* menu) {
        const qint64 id = object->id();
        menu->addAction(QObject::tr("Edit on the canvas"), [context, id] {
            context->setCanvasGraph(dynamic_cast<FactorGraph*>(context->findById(id)));
        });
        menu->addAction(QObject::tr("Run inference"), [context, id] {
            if (auto* g = dynamic_cast<FactorGraph*>(context->findById(id))) context->requestInference(g);
        });
    });
}  // namespace

namespace {
const char section[] = "FactorGraph";
}

FactorGraphDialog::FactorGraphDialog(FactorGraph* graph, QWidget* parentWidget) : SerializableDialog(graph, parentWidget) {}

void FactorGraphDialog::addControls(QBoxLayout* layout) {
    auto* g = dynamic_cast<FactorGraph*>(getSerializable());
    auto* top = new QFormLayout;
    method_ = new QComboBox(this);
    method_->setObjectName(QStringLiteral("inferenceMethod"));
    for (const InferenceRegistry::Method& m : InferenceRegistry::methods()) {
        method_->addItem(QString::fromStdString(m.name));
        method_->setItemData(method_->count() - 1, QString::fromStdString(m.summary), Qt::ToolTipRole);
    }
    top->addRow(tr("Method:"), method_);
    settingsForm_ = new QFormLayout;
    text_ = new QLineEdit(this);
    text_->setObjectName(QStringLiteral("inferenceSettingsText"));
    text_->setToolTip(tr("The same settings as one value, as in the setup file and fgcontrol-cli infer --method"));
    layout->addWidget(new QLabel(tr("Run inference with F5; the results appear in every message display and belief view."), this));
    layout->addLayout(top);
    layout->addLayout(settingsForm_);
    auto* textRow = new QFormLayout;
    textRow->addRow(tr("Settings:"), text_);
    layout->addLayout(textRow);
    showSettings(g ? g->inference() : InferenceRegistry::canonical("bp"));
    connect(method_, &QComboBox::currentTextChanged, this, [this](const QString& name) {
        if (updating_) return;
        showSettings(InferenceRegistry::canonical(name.toStdString()));
    });
    connect(text_, &QLineEdit::editingFinished, this, &FactorGraphDialog::applyText);
}

void FactorGraphDialog::showSettings(const InferenceSettings& settings) {
    updating_ = true;
    method_->setCurrentText(QString::fromStdString(settings.method()));
    while (settingsForm_->rowCount() > 0) settingsForm_->removeRow(0);
    controls_.clear();
    const InferenceRegistry::Method* m = InferenceRegistry::find(settings.method());
    for (const InferenceRegistry::Setting& s : m->settings) {
        const QString value = QString::fromStdString(*settings.find(s.key));
        QWidget* control = nullptr;
        if (s.kind == InferenceRegistry::Setting::Kind::Choice) {
            auto* combo = new QComboBox(this);
            for (const auto& names : s.choices) combo->addItem(QString::fromStdString(names.front()));
            combo->setCurrentText(value);
            connect(combo, &QComboBox::currentTextChanged, this, &FactorGraphDialog::updateText);
            control = combo;
        } else {
            auto* edit = new QLineEdit(value, this);
            connect(edit, &QLineEdit::textEdited, this, &FactorGraphDialog::updateText);
            control = edit;
        }
        control->setObjectName(QString::fromStdString(s.key));
        control->setToolTip(QString::fromStdString(s.summary + " (" + s.allowed() + ")"));
        controls_[s.key] = control;
        settingsForm_->addRow(QString::fromStdString(s.key) + QLatin1Char(':'), control);
    }
    setText(QString::fromStdString(settings.toString()));
    updating_ = false;
}

InferenceSettings FactorGraphDialog::currentSettings() const {
    InferenceSettings s(method_->currentText().toStdString());
    for (const auto& [key, control] : controls_) {
        QString value;
        if (auto* combo = qobject_cast<QComboBox*>(control))
            value = combo->currentText();
        else if (auto* edit = qobject_cast<QLineEdit*>(control))
            value = edit->text().trimmed();
        s.set(key, value.toStdString());
    }
    return InferenceRegistry::canonical(s);
}

void FactorGraphDialog::updateText() {
    if (updating_) return;
    try {
        setText(QString::fromStdString(currentSettings().toString()));
        text_->setStyleSheet(QString());
    } catch (const FWError& e) {
        text_->setStyleSheet(QStringLiteral("color: #b00020"));
        text_->setToolTip(QString::fromStdString(e.what()));
    }
}

void FactorGraphDialog::applyText() {
    try {
        showSettings(InferenceRegistry::canonical(text_->text().trimmed().toStdString()));
        text_->setStyleSheet(QString());
    } catch (const FWError& e) {
        text_->setStyleSheet(QStringLiteral("color: #b00020"));
        text_->setToolTip(QString::fromStdString(e.what()));
    }
}

void FactorGraphDialog::setText(const QString& text) {
    text_->setText(text);
    // The whole line in view, from its start (the method name first).
    text_->setMinimumWidth(text_->fontMetrics().horizontalAdvance(text) + 24);
    text_->setCursorPosition(0);
}

bool FactorGraphDialog::evaluateControls() {
    InferenceSettings settings;
    try {
        // The text wins when it was edited last and is valid.
        const InferenceSettings fromControls = currentSettings();
        settings = fromControls;
        const std::string typed = text_->text().trimmed().toStdString();
        if (typed != fromControls.toString()) settings = InferenceRegistry::canonical(typed);
    } catch (const FWError& e) {
        reportProblem(QString::fromStdString(e.what()));
        return false;
    }
    return applyParameter(QLatin1String(section), QStringLiteral("inference"), QString::fromStdString(settings.toString())) &&
           SerializableDialog::evaluateControls();
}
