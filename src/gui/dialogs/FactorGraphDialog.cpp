#include "gui/dialogs/FactorGraphDialog.h"

#include "factorgraph/FactorGraph.h"
#include "framework/FWPropertiesModel.h"
#include "gui/app/EditorContext.h"
#include "gui/views/ViewRegistry.h"

#include <QBoxLayout>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QMenu>
#include <QSpinBox>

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
    FWSerializable* g = getSerializable();
    auto value = [g](const char* name) { return FWPropertiesModel::currentValue(g, QLatin1String(section), QLatin1String(name)); };
    auto* form = new QFormLayout;
    method_ = new QComboBox(this);
    method_->addItems({QStringLiteral("bp"), QStringLiteral("maxprod"), QStringLiteral("exact")});
    method_->setCurrentText(value("method").toString());
    schedule_ = new QComboBox(this);
    schedule_->addItems({QStringLiteral("sequential"), QStringLiteral("parallel")});
    schedule_->setCurrentText(value("schedule").toString());
    damping_ = new QDoubleSpinBox(this);
    damping_->setRange(0, 0.999);
    damping_->setDecimals(3);
    damping_->setSingleStep(0.05);
    damping_->setValue(value("damping").toDouble());
    tolerance_ = new QDoubleSpinBox(this);
    tolerance_->setRange(0, 1);
    tolerance_->setDecimals(12);
    tolerance_->setValue(value("tolerance").toDouble());
    maxIterations_ = new QSpinBox(this);
    maxIterations_->setRange(1, 10000000);
    maxIterations_->setValue(value("maxIterations").toInt());
    threads_ = new QSpinBox(this);
    threads_->setRange(1, 64);
    threads_->setValue(value("threads").toInt());
    form->addRow(tr("Method:"), method_);
    form->addRow(tr("Schedule:"), schedule_);
    form->addRow(tr("Damping:"), damping_);
    form->addRow(tr("Tolerance:"), tolerance_);
    form->addRow(tr("Max. iterations:"), maxIterations_);
    form->addRow(tr("Threads (parallel schedule):"), threads_);
    layout->addWidget(new QLabel(tr("Run inference with F5; the results appear in every message display and belief view."), this));
    layout->addLayout(form);
}

bool FactorGraphDialog::evaluateControls() {
    const QString s = QLatin1String(section);
    return applyParameter(s, QStringLiteral("method"), method_->currentText()) &&
           applyParameter(s, QStringLiteral("schedule"), schedule_->currentText()) &&
           applyParameter(s, QStringLiteral("damping"), damping_->value()) &&
           applyParameter(s, QStringLiteral("tolerance"), tolerance_->value()) &&
           applyParameter(s, QStringLiteral("maxIterations"), maxIterations_->value()) &&
           applyParameter(s, QStringLiteral("threads"), threads_->value()) && SerializableDialog::evaluateControls();
}
