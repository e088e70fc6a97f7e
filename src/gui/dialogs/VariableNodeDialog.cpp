#include "gui/dialogs/VariableNodeDialog.h"

#include "factorgraph/EvidenceSource.h"
#include "factorgraph/VariableNode.h"
#include "gui/views/ViewRegistry.h"
#include "gui/commands/EvidenceCommand.h"
#include "gui/commands/ResizeVariableCommand.h"
#include "gui/dialogs/SoftEvidenceDialog.h"

#include <QBoxLayout>
#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QLineEdit>
#include <QSpinBox>

REGISTER_DIALOG(VariableNode, VariableNodeDialog)

namespace {
enum EvidenceKind { None = 0, Clamped = 1, Soft = 2 };
}

VariableNodeDialog::VariableNodeDialog(VariableNode* variable, QWidget* parentWidget)
    : ExtendedConnectorClassDialog(variable, parentWidget) {}

bool VariableNodeDialog::acceptsCandidate(const QString& linkName, FWSerializable* candidate) const {
    return linkName != QLatin1String("evidenceSource") || dynamic_cast<EvidenceSource*>(candidate) != nullptr;
}

void VariableNodeDialog::addControls(QBoxLayout* layout) {
    auto* v = dynamic_cast<VariableNode*>(getSerializable());
    auto* form = new QFormLayout;
    states_ = new QSpinBox(this);
    states_->setRange(1, 1 << 20);
    states_->setValue(v->states());
    observed_ = new QCheckBox(tr("observed (evidence from the linked source)"), this);
    observed_->setChecked(v->observed());
    evidenceKind_ = new QComboBox(this);
    evidenceKind_->addItems({tr("none"), tr("clamped to a state"), tr("soft vector")});
    clampState_ = new QSpinBox(this);
    clampState_->setRange(0, v->states() - 1);
    soft_ = new QLineEdit(this);
    soft_->setPlaceholderText(tr("one likelihood per state, e.g. 0.2 0.8"));
    const std::vector<double>& e = v->localEvidence();
    if (e.empty()) {
        evidenceKind_->setCurrentIndex(None);
    } else if (v->clampedState() >= 0) {
        evidenceKind_->setCurrentIndex(Clamped);
        clampState_->setValue(v->clampedState());
    } else {
        evidenceKind_->setCurrentIndex(Soft);
        QStringList parts;
        for (double x : e) parts << QString::number(x, 'g', 10);
        soft_->setText(parts.join(QLatin1Char(' ')));
    }
    form->addRow(tr("States:"), states_);
    form->addRow(tr("Evidence:"), evidenceKind_);
    form->addRow(tr("Clamped state:"), clampState_);
    form->addRow(tr("Soft evidence:"), soft_);
    form->addRow(QString(), observed_);
    layout->addLayout(form);
    ExtendedConnectorClassDialog::addControls(layout);
}

bool VariableNodeDialog::evaluateControls() {
    auto* v = dynamic_cast<VariableNode*>(getSerializable());
    if (!v) return false;
    if (states_->value() != v->states() && !run(new ResizeVariableCommand(context(), v->id(), states_->value())))
        return false;
    std::vector<double> evidence;
    if (evidenceKind_->currentIndex() == Clamped) {
        evidence.assign(static_cast<std::size_t>(v->states()), 0.0);
        const int s = std::min(clampState_->value(), v->states() - 1);
        evidence[static_cast<std::size_t>(s)] = 1.0;
    } else if (evidenceKind_->currentIndex() == Soft) {
        QString problem;
        const std::optional<std::vector<double>> values = SoftEvidenceDialog::parse(soft_->text(), &problem);
        if (!values) {
            reportProblem(problem);
            return false;
        }
        evidence = *values;
        if (static_cast<int>(evidence.size()) != v->states()) {
            reportProblem(tr("The soft vector needs %1 values.").arg(v->states()));
            return false;
        }
    }
    if (evidence != v->localEvidence() && !run(new EvidenceCommand(context(), v->id(), evidence))) return false;
    if (!applyParameter(QStringLiteral("VariableNode"), QStringLiteral("observed"), observed_->isChecked())) return false;
    return ExtendedConnectorClassDialog::evaluateControls();
}
