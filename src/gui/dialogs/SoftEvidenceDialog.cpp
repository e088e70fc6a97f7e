#include "gui/dialogs/SoftEvidenceDialog.h"

#include "factorgraph/VariableNode.h"
#include "gui/app/EditorContext.h"
#include "gui/commands/EvidenceCommand.h"
#include "gui/views/ErrorLine.h"

#include <QDialogButtonBox>
#include <QLabel>
#include <QLineEdit>
#include <QRegularExpression>
#include <QVBoxLayout>

SoftEvidenceDialog::SoftEvidenceDialog(EditorContext* context, qint64 variableId, QWidget* parent)
    : QDialog(parent), context_(context), variableId_(variableId) {
    setObjectName(QStringLiteral("softEvidenceDialog"));
    auto* variable = dynamic_cast<VariableNode*>(context_->findById(variableId_));
    const QString name = variable ? variable->name() : QString();
    const int states = variable ? variable->states() : 0;
    setWindowTitle(tr("Soft evidence on '%1'").arg(name));
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(new QLabel(tr("One likelihood per state (%1 values):").arg(states), this));
    values_ = new QLineEdit(this);
    values_->setObjectName(QStringLiteral("softEvidenceValues"));
    values_->setPlaceholderText(tr("e.g. 0.2 0.8"));
    layout->addWidget(values_);
    error_ = new ErrorLine(QStringLiteral("softEvidenceError"), this);
    layout->addWidget(error_);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    connect(buttons, &QDialogButtonBox::accepted, this, &SoftEvidenceDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    layout->addWidget(buttons);
}

std::optional<std::vector<double>> SoftEvidenceDialog::parse(const QString& text, QString* error) {
    std::vector<double> values;
    for (const QString& part : text.split(QRegularExpression(QStringLiteral("[\\s,;]+")), Qt::SkipEmptyParts)) {
        bool ok = false;
        const double x = part.toDouble(&ok);
        if (!ok) {
            if (error) *error = tr("'%1' is not a number").arg(part);
            return std::nullopt;
        }
        values.push_back(x);
    }
    return values;
}

void SoftEvidenceDialog::accept() {
    QString problem;
    const std::optional<std::vector<double>> values = parse(values_->text(), &problem);
    if (values && values->empty()) problem = tr("Type one likelihood per state");
    // A refused input stays in the field for the user to correct.
    if (problem.isEmpty() && values && !context_->push(new EvidenceCommand(context_, variableId_, *values)))
        problem = context_->lastRefusal();
    if (!problem.isEmpty()) {
        error_->setMessage(problem, context_);
        values_->setFocus();
        return;
    }
    QDialog::accept();
}
